#pragma once
// The project's own marker motions: a path of translation and rotation segments,
// sampled into a given number of poses (fewer poses = faster marker).

#include <vector>

#include "robot/PoseConversion.h"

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

}  // namespace vservo
