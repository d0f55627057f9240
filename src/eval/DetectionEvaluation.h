// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Detections compared with ground truth: the figures of `vservo eval` and `vservo_bench`.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <vservo/eval/DetectionRecord.h>
#include <vservo/io/GroundTruth.h>

namespace vservo {

struct FrameEvaluation {
  std::string frame;
  bool visible = false;
  bool trusted = false;
  DetectionStatus status = DetectionStatus::not_found;
  /// Distance of each detected point to its ground-truth point, for found frames with geometry.
  std::optional<std::array<double, 4>> errors;
  /// Trusted, found, every point within the tolerance.
  bool success = false;
  std::optional<double> ms;
};

struct Distribution {
  std::size_t count = 0;
  double median = 0, p95 = 0, max = 0;
};

struct RuntimeStats {
  std::size_t count = 0;
  double mean = 0, std = 0, median = 0;
};

struct EvaluationSummary {
  double tolerance = 5.0;
  std::size_t frames = 0;  ///< in both files
  std::size_t visible = 0;
  std::size_t trusted = 0;
  std::size_t trusted_found = 0;
  std::size_t successes = 0;
  std::size_t unreadable = 0;
  /// visible=0 frames, found or not: neither success nor false positive.
  std::size_t invisible_found = 0;
  std::size_t invisible_not_found = 0;
  /// visible=0 frames found with every point, those outside the image included, within the tolerance.
  std::size_t invisible_within_tolerance = 0;
  std::size_t only_in_detections = 0;
  std::size_t only_in_ground_truth = 0;
  /// Over all points of trusted found frames.
  Distribution point_error;
  RuntimeStats runtime;

  double success_rate() const { return trusted ? static_cast<double>(successes) / static_cast<double>(trusted) : 0.0; }
};

struct Evaluation {
  std::vector<FrameEvaluation> frames;  ///< in the order of the detections
  EvaluationSummary summary;
};

/// Compares over the frames present in both (matched by name).
Evaluation evaluate(const std::vector<DetectionRecord> &detections, const std::vector<GroundTruthFrame> &truth,
                    double tolerance);

Distribution distribution(const std::vector<double> &values);
RuntimeStats runtime_stats(const std::vector<double> &ms);

}  // namespace vservo
