#include <vservo/camera/Undistortion.h>

#include <visp3/core/vpPixelMeterConversion.h>

namespace vservo {

cv::Point2d undistorted_pixel(const vpCameraParameters &camera, const cv::Point2d &pixel)
{
  if (camera.get_projModel() == vpCameraParameters::perspectiveProjWithoutDistortion)
    return pixel;
  double x = 0.0, y = 0.0;
  vpPixelMeterConversion::convertPoint(camera, pixel.x, pixel.y, x, y);
  return {camera.get_u0() + camera.get_px() * x, camera.get_v0() + camera.get_py() * y};
}

}  // namespace vservo
