#include "sim/MotionGenerator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vservo {
namespace {

constexpr double kMetresPerRadian = 0.35;

double segment_length(const MotionSegment &segment, double pause_length)
{
  double translation = 0, rotation = 0;
  for (int i = 0; i < 3; ++i) {
    translation += segment.delta[i] * segment.delta[i];
    rotation += segment.delta[i + 3] * segment.delta[i + 3];
  }
  const double length = std::max(std::sqrt(translation) / kMetresPerRadian, std::sqrt(rotation));
  return length > 0 ? length : pause_length;
}

}  // namespace

std::vector<MotionSegment> project_motion_path()
{
  return {
      {{0.25, 0, 0, 0, 0, 0}},    // sideways, to the camera's left
      {{0, 0, 0.12, 0, 0, 0}},    // up
      {{0, 0, 0, 0.6, 0, 0}},     // roll about world z: the plate turns out of plane
      {{0, 0, 0, 0, 0, 0}},       // pause
      {{0, 0, 0, 0, 0.5, 0}},     // pitch about world y, the optical axis: in-plane rotation
      {{0, -0.15, 0, 0, 0, 0}},   // away from the camera
      {{-0.3, 0.15, -0.12, -0.6, -0.5, 0}},  // back past the start, diagonally
  };
}

std::vector<XyzRpy> sample_motion(const XyzRpy &start, const std::vector<MotionSegment> &segments, int pose_count,
                                  double pause_length)
{
  if (pose_count < 2)
    throw std::invalid_argument("a motion needs at least 2 poses, got " + std::to_string(pose_count));
  if (segments.empty())
    throw std::invalid_argument("a motion needs at least one segment");
  double total = 0;
  for (const MotionSegment &segment : segments)
    total += segment_length(segment, pause_length);

  std::vector<XyzRpy> poses;
  poses.reserve(pose_count);
  for (int k = 0; k < pose_count; ++k) {
    // Arc length of pose k along the path, then walk the segments to it.
    double remaining = total * k / (pose_count - 1);
    XyzRpy pose = start;
    for (const MotionSegment &segment : segments) {
      const double length = segment_length(segment, pause_length);
      const double fraction = std::min(1.0, remaining / length);
      for (int i = 0; i < 6; ++i)
        pose[i] += fraction * segment.delta[i];
      remaining -= length;
      if (remaining <= 0)
        break;
    }
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace vservo
