// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The window of `vservo detect --display`: each frame with the marker's points, their order,
// the centre, the marker's axes when its pose is known and the frame's detection time, drawn
// as ViSP's tutorials draw detections.

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <vservo/eval/DetectionRecord.h>

namespace vservo::cli {

class DetectionWindow {
public:
  /// The overlay's colours: the points p1..p4 and their numbers, the centre c, the
  /// quadrilateral p1-p2-p3-p4 and the text.
  static inline const vpColor kPointColour = vpColor::yellow;
  static inline const vpColor kCentreColour = vpColor::cyan;
  static inline const vpColor kOutlineColour = vpColor::orange;
  static inline const vpColor kTextColour = vpColor::red;

  explicit DetectionWindow(std::string title);

  /// Draws `frame` (8-bit BGR) with `record` over it and, when given, the marker frame's axes
  /// (10 cm) at `camera_T_marker` seen by `camera`. The window opens on the first frame and
  /// reopens when the frame size changes (open_display_window's errors). Returns false once
  /// the user has clicked in the window or pressed q (or Escape).
  bool show(const cv::Mat &frame, const DetectionRecord &record,
            const std::optional<vpHomogeneousMatrix> &camera_T_marker, const vpCameraParameters &camera);

  /// What the window shows, overlay included (vpDisplay::getImage); empty before show().
  vpImage<vpRGBa> screenshot() const;

private:
  void draw_detection(const DetectionRecord &record);

  std::string title_;
  vpImage<vpRGBa> image_;
  std::unique_ptr<vpDisplay> display_;
};

}  // namespace vservo::cli
