// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/DetectionWindow.h"

#include <cstdio>
#include <vector>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpImagePoint.h>

#include "apps/DisplayWindow.h"

namespace vservo::cli {
namespace {

vpImagePoint image_point(const cv::Point2d &p) { return vpImagePoint(p.y, p.x); }

std::string time_text(const DetectionRecord &record)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.2f ms", record.ms ? *record.ms : 0.0);
  return text;
}

}  // namespace

DetectionWindow::DetectionWindow(std::string title) : title_(std::move(title)) {}

bool DetectionWindow::show(const cv::Mat &frame, const DetectionRecord &record,
                           const std::optional<vpHomogeneousMatrix> &camera_T_marker, const vpCameraParameters &camera)
{
  if (image_.getWidth() != static_cast<unsigned>(frame.cols) || image_.getHeight() != static_cast<unsigned>(frame.rows))
    display_.reset();
  vpImageConvert::convert(frame, image_);
  if (!display_)
    display_ = open_display_window(image_, title_);
  vpDisplay::display(image_);
  if (camera_T_marker)
    vpDisplay::displayFrame(image_, *camera_T_marker, camera, 0.1, vpColor::none, 2);
  draw_detection(record);
  vpDisplay::displayText(image_, 20, 10, record.frame + "  " + time_text(record), kTextColour);
  vpDisplay::displayText(image_, static_cast<int>(image_.getHeight()) - 15, 10, "click or q: quit", kTextColour);
  vpDisplay::flush(image_);

  std::string key;
  const bool key_quit = vpDisplay::getKeyboardEvent(image_, key, false) && (key == "q" || key == "Q" || key == "\x1b");
  return !vpDisplay::getClick(image_, false) && !key_quit;
}

void DetectionWindow::draw_detection(const DetectionRecord &record)
{
  if (record.status != DetectionStatus::found) {
    vpDisplay::displayText(image_, 40, 10, "not found", kTextColour);
    return;
  }
  const std::vector<vpImagePoint> outline{image_point(record.points[0]), image_point(record.points[1]),
                                          image_point(record.points[2]), image_point(record.points[3])};
  vpDisplay::displayLine(image_, outline, true, kOutlineColour, 1);
  for (std::size_t k = 0; k < outline.size(); ++k) {
    vpDisplay::displayCross(image_, outline[k], 15, kPointColour, 3);
    vpDisplay::displayText(image_, outline[k] + vpImagePoint(-8, 10), std::to_string(k + 1), kPointColour);
  }
  vpDisplay::displayCross(image_, image_point(record.center), 15, kCentreColour, 3);
}

vpImage<vpRGBa> DetectionWindow::screenshot() const { return window_contents(image_, display_.get()); }

}  // namespace vservo::cli
