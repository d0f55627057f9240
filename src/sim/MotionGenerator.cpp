// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/MotionGenerator.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace vservo {
namespace {

constexpr double kMetresPerRadian = 0.35;
constexpr double kPi = 3.14159265358979323846;

// Uniform in [lo, hi) from the generator's raw 32-bit output: std::uniform_real_distribution's
// results may differ between standard libraries, this does not.
double uniform(std::mt19937 &random, double lo, double hi)
{
  return lo + (hi - lo) * (static_cast<double>(random()) / 4294967296.0);
}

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

SmoothPath project_smooth_path()
{
  return {{{0.12, 1, 0}, {0.08, 1, 1.0}, {0.08, 2, 0.5}, {0.35, 1, 2.0}, {0.3, 2, 0}, {0.25, 1.5, 0.3}}};
}

std::vector<XyzRpy> sample_smooth_motion(const XyzRpy &start, const SmoothPath &path, int pose_count)
{
  if (pose_count < 2)
    throw std::invalid_argument("a motion needs at least 2 poses, got " + std::to_string(pose_count));
  std::vector<XyzRpy> poses;
  poses.reserve(pose_count);
  for (int k = 0; k < pose_count; ++k) {
    const double s = static_cast<double>(k) / (pose_count - 1);
    XyzRpy pose = start;
    for (int i = 0; i < 6; ++i) {
      const SineComponent &c = path[i];
      pose[i] += c.amplitude * (std::sin(2 * kPi * c.cycles * s + c.phase) - std::sin(c.phase));
    }
    poses.push_back(pose);
  }
  return poses;
}

SmoothPath random_smooth_path(unsigned int seed)
{
  std::mt19937 random(seed);
  const SmoothPath reference = project_smooth_path();
  SmoothPath path;
  for (int i = 0; i < 6; ++i) {
    path[i].amplitude = reference[i].amplitude * uniform(random, 0.5, 1.0);
    path[i].cycles = uniform(random, 0.5, 2.0);
    path[i].phase = uniform(random, 0, 2 * kPi);
  }
  return path;
}

std::vector<MotionSegment> random_motion_path(unsigned int seed)
{
  std::mt19937 random(seed);
  // Up to the project path's extent: 0.25 m sideways, 0.15 m in depth, 0.6 rad of turn.
  const XyzRpy extent{0.25, 0.15, 0.12, 0.6, 0.5, 0.4};
  std::vector<MotionSegment> segments;
  XyzRpy offset{};  // the path stays within the extent around the start
  for (int n = 0; n < 7; ++n) {
    MotionSegment segment;
    const XyzRpy from = offset;
    if (uniform(random, 0, 1) >= 0.15) {  // else a pause
      const int moving = 1 + static_cast<int>(uniform(random, 0, 3));  // coordinates changing together
      for (int m = 0; m < moving; ++m) {
        const int i = static_cast<int>(uniform(random, 0, 6));
        offset[i] = uniform(random, -extent[i], extent[i]);
        segment.delta[i] = offset[i] - from[i];
      }
    }
    segments.push_back(segment);
  }
  return segments;
}

}  // namespace vservo
