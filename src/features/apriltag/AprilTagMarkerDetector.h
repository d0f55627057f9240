// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The AprilTag fiducial as a marker: the corners and centre of one chosen tag.

#include <memory>
#include <optional>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/features/apriltag/AprilTagLibrary.h>
#include <vservo/features/apriltag/AprilTagParams.h>
#include <vservo/features/MarkerDetector.h>

class vpDetectorAprilTag;

namespace vservo {

/// vpDetectorAprilTag (families 36h11, 25h9, 16h5, circle21h7; the apriltag library itself
/// for the four families Debian's ViSP build leaves out). Reference points: the corners of
/// tag `tag_id`'s black square as p1..p4 in the order of ViSP's getPolygon() (the apriltag
/// library's order: for a tag seen upright, p1 bottom-left, p2 bottom-right, p3 top-right,
/// p4 top-left, i.e. counter-clockwise in the image), and the centre the library computes
/// (the image of the tag's centre through its homography), in the project's pixel convention
/// ((0,0) the centre of the top-left pixel: the library's coordinates minus 0.5). No artwork
/// homography is given.
/// Tracking mode: the base class's region search around the previous answer, with the quads
/// found on an image decimated by the tag's size (a side of kDecimatedTagSidePx pixels left
/// after decimation, at most kMaxTrackingDecimation, never below params.decimation): the
/// library decodes and refines the corners at full resolution, so only the quad search is
/// coarser. The whole frame at params.decimation when the tag is not found there.
class AprilTagMarkerDetector : public MarkerDetector {
public:
  explicit AprilTagMarkerDetector(const AprilTagParams &params = {});
  ~AprilTagMarkerDetector() override;

  /// The tag's side in the decimated image that tracking keeps, and the largest decimation.
  static constexpr double kDecimatedTagSidePx = 48;
  static constexpr double kMaxTrackingDecimation = 4;

  std::string name() const override { return "apriltag"; }
  MarkerDetection detect(const cv::Mat &image) override;
  MarkerDetection track(const cv::Mat &image, const MarkerDetection &previous) override;
  using MarkerDetector::detect;

  /// Every tag of the family in the image, corners in the library's order and the library's
  /// pixel convention (the top-left pixel spans 0..1; the benchmark files use it too).
  std::vector<DecodedTag> decode(const cv::Mat &image);

  /// The tag's pose in the frame of `camera` (the intrinsics of the camera that took the
  /// image, in the project's pixel convention) from a detection of this detector, with
  /// params.tag_size (ViSP's tag frame: origin at the centre, x towards p2 - p1, y towards
  /// p4 - p1... as vpDetectorAprilTag::getPose). nullopt when tag_size is 0 or the detection
  /// was not found.
  std::optional<vpHomogeneousMatrix> pose(const MarkerDetection &detection, const vpCameraParameters &camera) const;

  const AprilTagParams &params() const { return params_; }

private:
  void set_decimation(double decimation);

  AprilTagParams params_;
  std::unique_ptr<vpDetectorAprilTag> visp_;
  std::unique_ptr<AprilTagLibraryDetector> library_;
  cv::Mat grey_buffer_;
};

}  // namespace vservo
