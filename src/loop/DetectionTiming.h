// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// How long the detector takes in the servo loop: a detection timed as the loop times it, the
// `--tau auto` estimate and the `--dt auto` rule.

#include <opencv2/core.hpp>

#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {

/// A detection the loop can servo on: found, with its four reference points.
bool has_marker_points(const MarkerDetection &detection);

/// The detector's answer on `image`, tracking from `previous` when it has the marker's points
/// (else a full detection); `ms` is set to the wall time it took.
MarkerDetection timed_detection(MarkerDetector &detector, const cv::Mat &image, const MarkerDetection &previous,
                                double &ms);

/// The `--dt auto` rule: the smallest multiple of 0.05 s (the course's dt grid) with
/// dt >= 3 tau, so that the arm has at least two thirds of every step to move.
double dt_for_tau(double tau);

/// The `--tau auto` estimate (seconds): the detector's mean wall time in the mode the loop
/// uses it, tracking from the previous frame's detection, on views of `motion` taken from
/// where a camera that follows the marker perfectly would be (the first frame's
/// camera-to-marker pose kept). Up to `frames` consecutive pairs spread over the motion, each
/// frame pair's first detection unmeasured.
double measure_detection_time(const MarkerMotion &motion, SceneRenderer &renderer, MarkerDetector &detector,
                              int frames = 20);

}  // namespace vservo
