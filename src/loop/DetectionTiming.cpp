// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/DetectionTiming.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <vservo/control/RobotKind.h>

namespace vservo {

bool has_marker_points(const MarkerDetection &detection) { return detection.found && detection.points.size() == 4; }

MarkerDetection timed_detection(MarkerDetector &detector, const cv::Mat &image, const MarkerDetection &previous,
                                double &ms)
{
  const auto start = std::chrono::steady_clock::now();
  MarkerDetection d = has_marker_points(previous) ? detector.track(image, previous) : detector.detect(image);
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return d;
}

double dt_for_tau(double tau)
{
  if (!(tau >= 0) || !std::isfinite(tau))
    throw std::invalid_argument("dt auto: tau must be a finite number of seconds >= 0, got " + std::to_string(tau));
  constexpr double grid = 0.05, tau_multiple = 3.0;
  // The 1e-9 keeps exact multiples (tau = 1/60 s gives 0.05 s, not 0.1 s).
  return grid * std::max(1.0, std::ceil(tau_multiple * tau / grid - 1e-9));
}

double measure_detection_time(const MarkerMotion &motion, SceneRenderer &renderer, MarkerDetector &detector,
                              int frames)
{
  const std::size_t poses = motion.world_T_marker.size();
  if (poses < 2 || frames < 1)
    throw std::invalid_argument("measuring the detection time needs a motion of at least two poses and one frame");
  const vpHomogeneousMatrix start_camera = make_robot(RobotKind::pa10, pa10_start_configuration()).state().world_T_camera;
  const vpHomogeneousMatrix marker_T_camera = motion.world_T_marker.front().inverse() * start_camera;
  // The camera that kept the first view of the marker one pose ago: the lag of a loop that
  // follows perfectly, so consecutive views move by what the loop's views move by.
  const auto view = [&](std::size_t k) {
    const std::size_t held = k == 0 ? 0 : k - 1;
    return renderer.render_bgr(motion.world_T_marker[held] * marker_T_camera, motion.world_T_marker[k], k);
  };
  const std::size_t pairs = std::min<std::size_t>(static_cast<std::size_t>(frames), poses - 1);
  double total = 0;
  for (std::size_t p = 0; p < pairs; ++p) {
    const std::size_t k = 1 + p * (poses - 1) / pairs;
    const MarkerDetection first = detector.detect(view(k - 1));  // unmeasured: what the loop tracks from
    const cv::Mat image = view(k);
    double ms = 0;
    timed_detection(detector, image, first, ms);
    total += ms;
  }
  return total / static_cast<double>(pairs) * 1e-3;
}

}  // namespace vservo
