// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/CameraImageSource.h>

#include <stdexcept>

namespace vservo {
namespace {

std::string size_text(const cv::Size &size) { return std::to_string(size.width) + " x " + std::to_string(size.height); }

}  // namespace

CameraImageSource::CameraImageSource(const std::string &camera, const cv::Size &image_size)
    : camera_(camera), image_size_(image_size), frames_(camera)
{
}

std::optional<Acquisition> CameraImageSource::acquire(std::size_t, const vpHomogeneousMatrix &)
{
  std::optional<Frame> frame = frames_.next();
  if (!frame)
    return std::nullopt;
  if (frame->image.size() != image_size_)
    throw std::runtime_error("camera " + camera_ + ": frame " + frame->name + " is " + size_text(frame->image.size()) +
                             " px, the camera's calibration " + size_text(image_size_) +
                             " px (--camera-params: the XML of this camera)");
  Acquisition acquisition;
  acquisition.image = std::move(frame->image);
  return acquisition;
}

std::optional<double> CameraImageSource::frame_period() const
{
  const double fps = frames_.frames_per_second();
  return fps > 0 ? std::optional<double>(1.0 / fps) : std::nullopt;
}

}  // namespace vservo
