#include <vservo/camera/CameraProjection.h>

#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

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

}  // namespace vservo
