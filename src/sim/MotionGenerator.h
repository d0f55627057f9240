// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The project's own marker motions: a path of translation and rotation segments,
// sampled into a given number of poses (fewer poses = faster marker).

#include <array>
#include <vector>

#include <vservo/robot/PoseConversion.h>

namespace vservo {

/// One straight piece of the path: the pose change (metres, radians) it adds.
struct MotionSegment {
  XyzRpy delta{};
};

/// The project's path: from the marker start pose, sideways, up, an out-of-plane turn, a
/// pause, an in-plane rotation, away from the camera, then back diagonally.
std::vector<MotionSegment> project_motion_path();

/// Samples `segments` from `start` into `pose_count` poses (the first is `start`). Each
/// segment gets a share of the poses proportional to its length, where 0.35 m of
/// translation counts as much as 1 rad of rotation (the course motions' ratio); a segment
/// with zero delta is a pause of `pause_length` such units.
std::vector<XyzRpy> sample_motion(const XyzRpy &start, const std::vector<MotionSegment> &segments, int pose_count,
                                  double pause_length = 0.3);

/// One pose coordinate of a smooth path: amplitude * sin(2 pi cycles s + phase) over s in [0, 1].
struct SineComponent {
  double amplitude = 0;  ///< metres or radians
  double cycles = 1;     ///< periods over the whole path
  double phase = 0;      ///< radians
};

/// x, y, z, roll, pitch, yaw of a smooth path.
using SmoothPath = std::array<SineComponent, 6>;

/// The project's smooth path: every coordinate a sine of its own frequency and phase, with
/// sideways, vertical and depth motion (+-0.12, +-0.08, +-0.08 m) and out-of-plane and
/// in-plane rotations (+-0.35, +-0.3, +-0.25 rad).
SmoothPath project_smooth_path();

/// Samples a smooth path into `pose_count` poses at s = k / (pose_count - 1); each coordinate's
/// sine is offset so that pose 0 is `start`.
std::vector<XyzRpy> sample_smooth_motion(const XyzRpy &start, const SmoothPath &path, int pose_count);

/// Random paths of the project's kinds and extent, from a seed (the same seed gives the same
/// path on every machine): for checking that the loop is not tuned to the shipped files.
SmoothPath random_smooth_path(unsigned int seed);
std::vector<MotionSegment> random_motion_path(unsigned int seed);

}  // namespace vservo
