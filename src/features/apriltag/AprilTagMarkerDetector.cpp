// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/apriltag/AprilTagMarkerDetector.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <visp3/vision/vpPose.h>

namespace vservo {
namespace {

vpDetectorAprilTag::vpAprilTagFamily visp_family(const std::string &family)
{
  static const std::map<std::string, vpDetectorAprilTag::vpAprilTagFamily> families{
      {"36h11", vpDetectorAprilTag::TAG_36h11},
      {"25h9", vpDetectorAprilTag::TAG_25h9},
      {"16h5", vpDetectorAprilTag::TAG_16h5},
      {"circle21h7", vpDetectorAprilTag::TAG_CIRCLE21h7}};
  return families.at(family);
}

// The tag's longest side in the previous answer, pixels.
double tag_side_px(const MarkerDetection &previous)
{
  double side = 0;
  for (std::size_t k = 0; k < previous.points.size(); ++k) {
    const vpImagePoint &a = previous.points[k], &b = previous.points[(k + 1) % previous.points.size()];
    side = std::max(side, std::hypot(a.get_u() - b.get_u(), a.get_v() - b.get_v()));
  }
  return side;
}

bool inside(const cv::Point2d &p, const cv::Size &size)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 &&
         p.y <= size.height - 1;
}

}  // namespace

AprilTagMarkerDetector::AprilTagMarkerDetector(const AprilTagParams &params) : params_(params)
{
  validate(params_);
  if (visp_detects_family(params_.family)) {
    visp_ = std::make_unique<vpDetectorAprilTag>(visp_family(params_.family));
    visp_->setAprilTagQuadDecimate(static_cast<float>(params_.decimation));
    visp_->setAprilTagNbThreads(params_.threads);
  } else {
    library_ = std::make_unique<AprilTagLibraryDetector>(params_.family, params_.decimation, params_.threads);
  }
}

AprilTagMarkerDetector::~AprilTagMarkerDetector() = default;

std::vector<DecodedTag> AprilTagMarkerDetector::decode(const cv::Mat &image)
{
  cv::Mat grey;
  if (image.type() == CV_8UC1)
    grey = image;
  else if (image.type() == CV_8UC3)
    cv::cvtColor(image, grey_buffer_, cv::COLOR_BGR2GRAY), grey = grey_buffer_;
  else
    return {};
  if (grey.cols < 8 || grey.rows < 8)
    return {};
  if (library_)
    return library_->detect(grey.isContinuous() ? grey : grey.clone());
  vpImage<unsigned char> frame;
  vpImageConvert::convert(grey, frame);
  std::vector<DecodedTag> tags;
  if (!visp_->detect(frame))
    return tags;
  const std::vector<int> ids = visp_->getTagsId();
  const std::vector<std::vector<vpImagePoint>> polygons = visp_->getTagsCorners();
  for (std::size_t k = 0; k < ids.size() && k < polygons.size(); ++k) {
    if (polygons[k].size() != 4)
      continue;
    DecodedTag tag;
    tag.id = ids[k];
    cv::Point2d sum(0, 0);
    for (int c = 0; c < 4; ++c) {
      tag.corners[c] = cv::Point2d(polygons[k][c].get_u(), polygons[k][c].get_v());
      sum += tag.corners[c];
    }
    // ViSP does not return the library's centre: the intersection of the diagonals is the
    // image of the tag's centre under any homography.
    const cv::Point2d a = tag.corners[0], b = tag.corners[2], c = tag.corners[1], d = tag.corners[3];
    const cv::Point2d r = b - a, s = d - c;
    const double denominator = r.x * s.y - r.y * s.x;
    tag.centre = std::abs(denominator) > 1e-9 ? a + r * (((c - a).x * s.y - (c - a).y * s.x) / denominator) : sum / 4.0;
    tags.push_back(tag);
  }
  return tags;
}

MarkerDetection AprilTagMarkerDetector::detect(const cv::Mat &image)
{
  for (const DecodedTag &tag : decode(image)) {
    if (tag.id != params_.tag_id)
      continue;
    const cv::Point2d to_project(-0.5, -0.5);
    bool all_inside = inside(tag.centre + to_project, image.size());
    for (const cv::Point2d &p : tag.corners)
      all_inside = all_inside && inside(p + to_project, image.size());
    if (!all_inside)
      continue;
    // The library puts pixel centres at +0.5 (its top-left pixel spans 0..1); the project's
    // convention has them at integers.
    MarkerDetection detection;
    detection.found = true;
    for (const cv::Point2d &p : tag.corners)
      detection.points.emplace_back(p.y - 0.5, p.x - 0.5);
    detection.center = vpImagePoint(tag.centre.y - 0.5, tag.centre.x - 0.5);
    return detection;
  }
  return MarkerDetection::not_found();
}

void AprilTagMarkerDetector::set_decimation(double decimation)
{
  if (visp_)
    visp_->setAprilTagQuadDecimate(static_cast<float>(decimation));
  else
    library_->set_decimation(decimation);
}

MarkerDetection AprilTagMarkerDetector::track(const cv::Mat &image, const MarkerDetection &previous)
{
  if (previous.found && previous.points.size() == 4) {
    const double decimation = std::clamp(std::floor(tag_side_px(previous) / kDecimatedTagSidePx), params_.decimation,
                                         std::max(params_.decimation, kMaxTrackingDecimation));
    set_decimation(decimation);
    const MarkerDetection local = search_around(image, previous);
    set_decimation(params_.decimation);
    if (local.found)
      return local;
  }
  return detect(image);
}

std::optional<vpHomogeneousMatrix> AprilTagMarkerDetector::pose(const MarkerDetection &detection,
                                                                 const vpCameraParameters &camera) const
{
  if (!detection.found || detection.points.size() != 4 || params_.tag_size <= 0.0)
    return std::nullopt;
  // ViSP's tag frame (vpDetectorAprilTag::getPose without z alignment): p1..p4 at
  // (-s/2, -s/2), (s/2, -s/2), (s/2, s/2), (-s/2, s/2) on z = 0.
  const double h = params_.tag_size / 2.0;
  const double object[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  vpPose estimator;
  for (int k = 0; k < 4; ++k) {
    vpPoint point(object[k][0], object[k][1], 0.0);
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, detection.points[static_cast<std::size_t>(k)], x, y);
    point.set_x(x);
    point.set_y(y);
    estimator.addPoint(point);
  }
  // Four coplanar points: either linear start can land in the wrong one of the two planar
  // solutions; the refined pose with the smaller residual is kept (ViSP's BEST_RESIDUAL idea).
  std::optional<vpHomogeneousMatrix> best;
  double best_residual = 0.0;
  for (const vpPose::vpPoseMethodType method : {vpPose::DEMENTHON_VIRTUAL_VS, vpPose::LAGRANGE_VIRTUAL_VS}) {
    vpHomogeneousMatrix camera_T_tag;
    try {
      estimator.computePose(method, camera_T_tag);
    } catch (const vpException &) {
      continue;
    }
    const double residual = estimator.computeResidual(camera_T_tag);
    if (!best || residual < best_residual)
      best = camera_T_tag, best_residual = residual;
  }
  return best;
}

}  // namespace vservo
