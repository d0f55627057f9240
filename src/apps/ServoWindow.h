// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The window of `vservo servo --display`: the camera view with the detected points and their
// targets drawn (loop/LoopVideo.h), and, when the run commands a camera velocity without
// moving a robot (`--robot none`), that twist as an arrow and numbers.

#include <memory>
#include <optional>

#include <opencv2/core.hpp>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo::cli {

class ServoWindow {
public:
  /// The arrow's and the numbers' colour.
  static inline const vpColor kTwistColour = vpColor::orange;
  /// The arrow is the twist's translation (vx, vy) in the image plane, from the image centre
  /// (the camera's x and y axes are the image's u and v), at this many pixels per m/s, cut at
  /// a third of the image's smaller side (the numbers say how far it goes).
  static constexpr double kArrowPxPerMetrePerSecond = 1000.0;

  /// Draws `view` (8-bit BGR, overlay already drawn) and, when given, the camera twist
  /// (vx, vy, vz, wx, wy, wz in m/s and rad/s, the camera frame). The window opens on the
  /// first frame (open_display_window's errors).
  void show(const cv::Mat &view, const std::optional<vpColVector> &camera_twist);

  /// What the window shows, overlay included (vpDisplay::getImage); empty before show().
  vpImage<vpRGBa> screenshot() const;

private:
  void draw_twist(const vpColVector &twist);

  vpImage<vpRGBa> image_;
  std::unique_ptr<vpDisplay> display_;
};

}  // namespace vservo::cli
