// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/ServoWindow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpImagePoint.h>

#include "apps/DisplayWindow.h"

namespace vservo::cli {
namespace {

std::string three_numbers(const char *name, double a, double b, double c, const char *unit)
{
  char text[96];
  std::snprintf(text, sizeof text, "%s %+.4f %+.4f %+.4f %s", name, a, b, c, unit);
  return text;
}

}  // namespace

void ServoWindow::show(const cv::Mat &view, const std::optional<vpColVector> &camera_twist)
{
  vpImageConvert::convert(view, image_);
  if (!display_)
    display_ = open_display_window(image_, "vservo closed loop");
  vpDisplay::display(image_);
  if (camera_twist)
    draw_twist(*camera_twist);
  vpDisplay::flush(image_);
}

void ServoWindow::draw_twist(const vpColVector &twist)
{
  if (twist.size() != 6)
    throw std::invalid_argument("servo window: a camera twist has 6 components, got " + std::to_string(twist.size()));
  const double width = image_.getWidth(), height = image_.getHeight();
  const vpImagePoint centre(height / 2, width / 2);
  const double du = kArrowPxPerMetrePerSecond * twist[0], dv = kArrowPxPerMetrePerSecond * twist[1];
  const double length = std::hypot(du, dv);
  const double shown = std::min(length, std::min(width, height) / 3);
  if (shown >= 1)
    vpDisplay::displayArrow(image_, centre, centre + vpImagePoint(dv * shown / length, du * shown / length),
                            kTwistColour, 12, 6, 3);
  const int bottom = static_cast<int>(height);
  vpDisplay::displayText(image_, bottom - 40, 10, three_numbers("v", twist[0], twist[1], twist[2], "m/s"),
                         kTwistColour);
  vpDisplay::displayText(image_, bottom - 20, 10, three_numbers("w", twist[3], twist[4], twist[5], "rad/s"),
                         kTwistColour);
}

vpImage<vpRGBa> ServoWindow::screenshot() const { return window_contents(image_, display_.get()); }

}  // namespace vservo::cli
