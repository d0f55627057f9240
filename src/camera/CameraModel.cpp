// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/camera/CameraModel.h>

#include <stdexcept>

namespace vservo {

CameraModel course_camera()
{
  constexpr double focal_length_px = 823.0;
  const cv::Size image_size(1024, 768);
  return {vpCameraParameters(focal_length_px, focal_length_px, image_size.width / 2.0, image_size.height / 2.0),
          image_size};
}

bool inside_image(const cv::Size &image_size, double u, double v)
{
  return u >= -0.5 && u <= image_size.width - 0.5 && v >= -0.5 && v <= image_size.height - 0.5;
}

void check_pinhole_camera(const CameraModel &camera, const std::string &user)
{
  if (camera.image_size.width <= 0 || camera.image_size.height <= 0)
    throw std::invalid_argument(user + ": the camera has no image size (" +
                                std::to_string(camera.image_size.width) + " x " +
                                std::to_string(camera.image_size.height) + " px); course_camera() is 1024 x 768");
  const vpCameraParameters &p = camera.parameters;
  const bool pinhole = p.get_projModel() == vpCameraParameters::perspectiveProjWithoutDistortion ||
                       (p.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion && p.get_kud() == 0 &&
                        p.get_kdu() == 0);
  if (!pinhole)
    throw std::invalid_argument(user + ": the camera has a lens distortion (kud " + std::to_string(p.get_kud()) +
                                ", kdu " + std::to_string(p.get_kdu()) +
                                "); the simulated views are those of a distortion-free pinhole");
  if (!(p.get_px() > 0) || !(p.get_py() > 0))
    throw std::invalid_argument(user + ": the camera's px and py must be > 0 pixels");
}

}  // namespace vservo
