// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/camera/CameraProjection.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpPoint.h>

namespace vservo {

cv::Matx33d camera_matrix(const vpCameraParameters &camera)
{
  const vpMatrix K = camera.get_K();
  cv::Matx33d out;
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 3; ++c)
      out(static_cast<int>(r), static_cast<int>(c)) = K[r][c];
  return out;
}

cv::Point2d pixel_of(const vpCameraParameters &camera, double x, double y)
{
  cv::Point2d pixel;
  vpMeterPixelConversion::convertPoint(camera, x, y, pixel.x, pixel.y);
  return pixel;
}

cv::Point2d normalised_of(const vpCameraParameters &camera, const cv::Point2d &pixel)
{
  cv::Point2d normalised;
  vpPixelMeterConversion::convertPoint(camera, pixel.x, pixel.y, normalised.x, normalised.y);
  return normalised;
}

// Not vpMeterPixelConversion of (X / Z, Y / Z): ViSP rounds (X / Z) px where this rounds
// (px X) / Z, the order the renderer, the exact projections and their CSVs are computed in.
bool project_to_pixel(const vpCameraParameters &camera, const vpColVector &point_in_camera, double &u, double &v)
{
  const double z = point_in_camera[2];
  if (!(z > 1e-9))
    return false;
  u = camera.get_u0() + camera.get_px() * point_in_camera[0] / z;
  v = camera.get_v0() + camera.get_py() * point_in_camera[1] / z;
  return true;
}

// Not vpPixelMeterConversion times z: ViSP multiplies by 1 / px, this divides by px after
// scaling by z, the rounding the synthetic sequences' poses are computed with.
vpColVector point_at_depth(const vpCameraParameters &camera, const cv::Point2d &pixel, double z)
{
  return vpColVector({(pixel.x - camera.get_u0()) * z / camera.get_px(), (pixel.y - camera.get_v0()) * z / camera.get_py(),
                      z});
}

ExactProjection project_object_points(const CameraModel &camera, const vpHomogeneousMatrix &camera_T_object,
                                      const std::vector<vpColVector> &points)
{
  ExactProjection out;
  out.normalised.assign(points.size(), {});
  out.pixels.assign(points.size(), {});
  out.depths.assign(points.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    vpPoint p(points[i][0], points[i][1], points[i][2]);
    p.track(camera_T_object);
    out.depths[i] = p.get_Z();
    if (!(p.get_Z() > 1e-9)) {
      out.in_front = out.in_image = false;
      continue;
    }
    out.normalised[i] = {p.get_x(), p.get_y()};
    out.pixels[i] = pixel_of(camera.parameters, p.get_x(), p.get_y());
    out.in_image = out.in_image && inside_image(camera.image_size, out.pixels[i].x, out.pixels[i].y);
  }
  return out;
}

double max_pixel_distance(const std::vector<cv::Point2d> &a, const std::vector<cv::Point2d> &b)
{
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return worst;
}

}  // namespace vservo
