// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SensitivitySweep.h>

#include <chrono>
#include <stdexcept>

#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/eval/DetectionRecord.h>

namespace vservo {
namespace {

// The grid over which the plate (0.25 m at 0.5 m: 412 px across) stays entirely in view with
// a 30 px margin, so that the jitter (up to ~15 px at a corner) never takes a corner out.
const std::vector<double> kGridU{236, 328, 420, 512, 604, 696, 788};
const std::vector<double> kGridV{236, 310, 384, 458, 532};

std::vector<double> steps(double from, double to, double step)
{
  std::vector<double> values;
  for (double v = from; v <= to + 1e-9; v += step)
    values.push_back(v);
  return values;
}

void set_factor(const std::string &factor, double value, SensitivitySample &s)
{
  if (factor == "position_u")
    s.view.centre_px.x = value;
  else if (factor == "position_v")
    s.view.centre_px.y = value;
  else if (factor == "roll_deg")
    s.view.roll_deg = value;
  else if (factor == "tilt_x_deg")
    s.view.tilt_x_deg = value;
  else if (factor == "tilt_y_deg")
    s.view.tilt_y_deg = value;
  else if (factor == "distance_m")
    s.view.distance_m = value;
  else if (factor == "gain")
    s.conditions.sensor.illumination_gain = value;
  else if (factor == "gamma")
    s.conditions.gamma = value;
  else if (factor == "gradient")
    s.conditions.gradient = value;
  else if (factor == "blur_sigma_px")
    s.conditions.sensor.blur_sigma_px = value;
  else if (factor == "motion_blur_px")
    s.conditions.motion_blur_px = value;
  else if (factor == "noise_sigma")
    s.conditions.sensor.noise_sigma = value;
  else if (factor == "jpeg_quality")
    s.conditions.jpeg_quality = static_cast<int>(value);
  else
    throw std::logic_error("unhandled sensitivity factor " + factor);
}

std::size_t factor_index(const std::string &name)
{
  const std::vector<SensitivityFactor> all = sensitivity_factors();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].name == name)
      return k;
  throw std::invalid_argument("unknown sensitivity factor '" + name + "'");
}

}  // namespace

std::vector<SensitivityFactor> sensitivity_factors()
{
  return {
      {"position_u", 512, kGridU, kGridV, valid::image_position_px},
      {"position_v", 384, kGridV, kGridU, valid::image_position_px},
      {"roll_deg", 0, steps(0, 360, 30), {}, valid::roll_deg},
      {"tilt_x_deg", 0, {0, 10, 20, 30, 40, 50, 60, 70, 80, 85}, {}, valid::tilt_deg},
      {"tilt_y_deg", 0, {0, 10, 20, 30, 40, 50, 60, 70, 80, 85}, {}, valid::tilt_deg},
      {"distance_m", 0.5, {0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.7, 1.0, 1.3, 1.6, 2.0, 2.5}, {}, valid::marker_distance_m},
      {"gain", 1, {0.1, 0.2, 0.3, 0.5, 0.7, 1, 1.5, 2, 2.5, 3}, {}, valid::illumination_gain},
      {"gamma", 1, {0.3, 0.4, 0.5, 0.7, 1, 1.5, 2, 2.5, 3}, {}, valid::gamma},
      {"gradient", 0, steps(0, 1, 0.1), {}, valid::illumination_gradient},
      {"blur_sigma_px", 0, {0, 0.5, 1, 1.5, 2, 3, 4, 5, 6}, {}, valid::blur_sigma_px},
      {"motion_blur_px", 0, {0, 2, 5, 10, 15, 20, 25, 30, 40}, {}, valid::motion_blur_px},
      {"noise_sigma", 0, {0, 2, 5, 10, 15, 20, 25, 30, 40}, {}, valid::noise_sigma},
      {"jpeg_quality", 100, {100, 90, 80, 70, 60, 50, 40, 30, 20, 10, 5}, {}, valid::jpeg_quality},
  };
}

SensitivityFactor sensitivity_factor(const std::string &name)
{
  std::string names;
  for (const SensitivityFactor &f : sensitivity_factors()) {
    if (f.name == name)
      return f;
    names += (names.empty() ? "" : ", ") + f.name;
  }
  throw std::invalid_argument("unknown sensitivity factor '" + name + "'; factors: " + names);
}

std::vector<SensitivitySample> sensitivity_samples(const SensitivityFactor &factor, std::size_t value_index,
                                                   int samples, std::uint64_t seed)
{
  const int count = factor.cross_grid.empty() ? samples : static_cast<int>(factor.cross_grid.size());
  std::vector<SensitivitySample> result;
  for (int k = 0; k < count; ++k) {
    cv::RNG rng(((seed * 131 + factor_index(factor.name)) * 1009 + value_index) * 10007 + static_cast<std::uint64_t>(k) + 1);
    SensitivitySample s;
    if (!factor.cross_grid.empty())
      set_factor(factor.name == "position_u" ? "position_v" : "position_u", factor.cross_grid[k], s);
    s.view.centre_px += cv::Point2d(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    s.view.distance_m *= 1.0 + rng.uniform(-0.01, 0.01);
    s.view.roll_deg += rng.uniform(-2.0, 2.0);
    s.view.tilt_x_deg += rng.uniform(-2.0, 2.0);
    s.view.tilt_y_deg += rng.uniform(-2.0, 2.0);
    s.conditions.sensor.noise_seed = rng.next();
    s.conditions.motion_blur_angle_rad = rng.uniform(0.0, CV_PI);
    s.conditions.gradient_angle_rad = rng.uniform(0.0, 2 * CV_PI);
    // The factor's own value is exact, not jittered (a position, a distance, a tilt).
    set_factor(factor.name, factor.values.at(value_index), s);
    result.push_back(s);
  }
  return result;
}

std::vector<SensitivityRow> run_sensitivity(SyntheticScene &scene, MarkerDetector &detector, const std::string &marker,
                                            const SensitivityOptions &options, const SensitivityProgress &progress)
{
  if (options.samples < 1)
    throw std::invalid_argument("sensitivity: samples per setting must be >= 1");
  std::vector<SensitivityRow> rows;
  for (const SensitivityFactor &factor : options.factors) {
    for (std::size_t v = 0; v < factor.values.size(); ++v) {
      std::vector<DetectionRecord> detections;
      std::vector<GroundTruthFrame> truth;
      const std::vector<SensitivitySample> samples = sensitivity_samples(factor, v, options.samples, options.seed);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const std::string name = "sample" + std::to_string(k);
        const GroundTruthFrame t = scene.ground_truth(samples[k].view, name);
        if (!t.visible)
          continue;
        const SyntheticFrame frame = scene.render(samples[k].view, samples[k].conditions, 0, name);
        const auto start = std::chrono::steady_clock::now();
        const MarkerDetection detection = detector.detect(frame.image);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        detections.push_back(to_detection_record(name, detection, ms));
        truth.push_back(frame.truth);
      }
      // The same arithmetic as `vservo eval`.
      const EvaluationSummary s = evaluate(detections, truth, options.tolerance_px).summary;
      SensitivityRow row;
      row.marker = marker;
      row.factor = factor.name;
      row.value = factor.values[v];
      row.samples = s.trusted;
      row.success_rate = s.success_rate();
      if (s.point_error.count > 0) {
        row.median_err_px = s.point_error.median;
        row.p95_err_px = s.point_error.p95;
      }
      if (s.runtime.count > 0)
        row.median_ms = s.runtime.median;
      rows.push_back(row);
      if (progress)
        progress(row);
    }
  }
  return rows;
}

}  // namespace vservo
