// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/eval/DetectionEvaluation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <vservo/core/Statistics.h>

namespace vservo {

Distribution distribution(const std::vector<double> &values)
{
  Distribution d;
  d.count = values.size();
  if (values.empty())
    return d;
  d.median = percentile(values, 50.0);
  d.p95 = percentile(values, 95.0);
  d.max = *std::max_element(values.begin(), values.end());
  return d;
}

RuntimeStats runtime_stats(const std::vector<double> &ms)
{
  RuntimeStats r;
  r.count = ms.size();
  if (ms.empty())
    return r;
  r.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
  double squares = 0.0;
  for (const double v : ms)
    squares += (v - r.mean) * (v - r.mean);
  r.std = ms.size() > 1 ? std::sqrt(squares / static_cast<double>(ms.size() - 1)) : 0.0;
  r.median = percentile(ms, 50.0);
  return r;
}

Evaluation evaluate(const std::vector<DetectionRecord> &detections, const std::vector<GroundTruthFrame> &truth,
                    double tolerance)
{
  std::map<std::string, const GroundTruthFrame *> by_name;
  for (const GroundTruthFrame &t : truth)
    by_name[t.frame] = &t;

  Evaluation result;
  EvaluationSummary &s = result.summary;
  s.tolerance = tolerance;
  std::vector<double> point_errors, times;
  std::size_t matched = 0;
  for (const DetectionRecord &d : detections) {
    const auto found_truth = by_name.find(d.frame);
    if (found_truth == by_name.end()) {
      ++s.only_in_detections;
      continue;
    }
    ++matched;
    const GroundTruthFrame &t = *found_truth->second;
    FrameEvaluation f;
    f.frame = d.frame;
    f.visible = t.visible;
    f.trusted = t.trusted;
    f.status = d.status;
    f.ms = d.ms;
    ++s.frames;
    s.visible += t.visible ? 1 : 0;
    s.trusted += t.trusted ? 1 : 0;
    s.unreadable += d.status == DetectionStatus::unreadable ? 1 : 0;
    if (d.ms)
      times.push_back(*d.ms);
    const bool found = d.status == DetectionStatus::found;
    if (!t.visible)
      ++(found ? s.invisible_found : s.invisible_not_found);
    if (found && t.geometry) {
      std::array<double, 4> errors{};
      for (int k = 0; k < 4; ++k)
        errors[k] = cv::norm(d.points[k] - t.geometry->points[k]);
      f.errors = errors;
      const bool within = *std::max_element(errors.begin(), errors.end()) <= tolerance;
      if (!t.visible)
        s.invisible_within_tolerance += within ? 1 : 0;
      if (t.trusted) {
        ++s.trusted_found;
        point_errors.insert(point_errors.end(), errors.begin(), errors.end());
        f.success = within;
        s.successes += f.success ? 1 : 0;
      }
    }
    result.frames.push_back(f);
  }
  s.only_in_ground_truth = truth.size() - matched;
  s.point_error = distribution(point_errors);
  s.runtime = runtime_stats(times);
  return result;
}

}  // namespace vservo
