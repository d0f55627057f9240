// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// AprilTag detection with the apriltag C library directly, for the tag families that ViSP
// 3.5 as packaged by Debian 12 leaves out (it is built without its "big family" option:
// circle49h12, custom48h12, standard41h12, standard52h13). It is the detector ViSP wraps.

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

/// One decoded tag: corners in the library's order (the order of ViSP's getPolygon()), in
/// the library's pixel convention: the top-left pixel spans 0..1 (its centre is 0.5, 0.5).
struct DecodedTag {
  int id = -1;
  std::array<cv::Point2d, 4> corners;
  cv::Point2d centre;
};

class AprilTagLibraryDetector {
public:
  /// `family` is one of circle49h12, custom48h12, standard41h12, standard52h13 (also
  /// 36h11, 25h9, 16h5, circle21h7). Throws std::invalid_argument for another name.
  AprilTagLibraryDetector(const std::string &family, double decimation, int threads);
  ~AprilTagLibraryDetector();
  AprilTagLibraryDetector(const AprilTagLibraryDetector &) = delete;
  AprilTagLibraryDetector &operator=(const AprilTagLibraryDetector &) = delete;

  /// Every tag of the family in `grey` (CV_8UC1).
  std::vector<DecodedTag> detect(const cv::Mat &grey) const;

  /// The quad search's decimation from now on (>= 1).
  void set_decimation(double decimation);

private:
  struct Handles;
  Handles *handles_;
};

/// True for the families vpDetectorAprilTag handles in this ViSP build.
bool visp_detects_family(const std::string &family);

}  // namespace vservo
