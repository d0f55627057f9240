// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/ExactProjections.h>

#include <algorithm>
#include <stdexcept>

#include <vservo/camera/CameraProjection.h>

namespace vservo {

ExactProjections::ExactProjections(const MarkerMotion &motion, const CameraModel &camera, const ServoedPoints &points,
                                   const MeasurementNoise &noise)
    : motion_(motion), camera_(camera), points_(points.in_marker), noise_(noise), rng_(noise.seed)
{
  check_pinhole_camera(camera, "exact projections");
  if (!(noise.pixel_sigma >= 0) || !(noise.drop_probability >= 0 && noise.drop_probability <= 1) ||
      !(noise.burst_probability >= 0 && noise.burst_probability <= 1) || noise.burst_min < 1 ||
      noise.burst_max < noise.burst_min)
    throw std::invalid_argument("exact projections: the noise needs sigma >= 0, probabilities in [0, 1] and "
                                "1 <= burst_min <= burst_max");
}

// A burst, once started, drops burst_min..burst_max frames; between bursts a frame is dropped
// on its own with drop_probability.
bool ExactProjections::dropped()
{
  std::uniform_real_distribution<double> unit(0, 1);
  if (burst_left_ == 0 && noise_.burst_probability > 0 && unit(rng_) < noise_.burst_probability)
    burst_left_ = std::uniform_int_distribution<int>(noise_.burst_min, noise_.burst_max)(rng_);
  const bool drop = burst_left_ > 0 || (noise_.drop_probability > 0 && unit(rng_) < noise_.drop_probability);
  burst_left_ = std::max(0, burst_left_ - 1);
  return drop;
}

std::optional<Acquisition> ExactProjections::acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera)
{
  if (k >= motion_.world_T_marker.size())
    return std::nullopt;
  const vpHomogeneousMatrix &world_T_marker = motion_.world_T_marker[k];
  Acquisition frame;
  frame.truth = FrameTruth{world_T_marker, camera_};
  const ExactProjection exact = project_object_points(camera_, world_T_camera.inverse() * world_T_marker, points_);
  MeasuredPoints &measured = frame.measured.emplace();
  if (!exact.in_front || (k > 0 && dropped())) {
    dropped_ += exact.in_front ? 1 : 0;
    return frame;
  }
  measured.found = true;
  if (noise_.pixel_sigma > 0) {
    std::normal_distribution<double> noise(0.0, noise_.pixel_sigma);
    for (const cv::Point2d &p : exact.pixels) {
      const double du = noise(rng_);
      const double dv = noise(rng_);
      measured.normalised.push_back(normalised_of(camera_.parameters, p + cv::Point2d(du, dv)));
    }
  } else {
    measured.normalised = exact.normalised;
  }
  return frame;
}

}  // namespace vservo
