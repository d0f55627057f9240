// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/DesiredFeaturesFile.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <vservo/eval/DetectionCsv.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/sim/PlateGeometry.h>

namespace vservo::cli {
namespace {

// Far above the reprojection error of a detection of the right marker, far below that of the
// mirrored order of the same square.
constexpr double kMaxReprojectionPx = 2.0;

MarkerDetection detection_of(const DetectionRecord &record)
{
  MarkerDetection d;
  d.found = true;
  for (const cv::Point2d &p : record.points)
    d.points.emplace_back(p.y, p.x);
  d.center = vpImagePoint(record.center.y, record.center.x);
  return d;
}

// The largest distance between the detection's points and their reprojection at the plate
// pose that explains them best; nullopt when no pose is found or the camera is behind the
// plate there (on its -z side: features/MarkerPlate.h), which the mirrored order gives.
std::optional<double> reprojection_error_px(const MarkerDetection &detection, const MarkerArtwork &artwork,
                                            const vpCameraParameters &camera)
{
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  const std::optional<vpHomogeneousMatrix> pose = marker_pose_from_detection(detection, artwork, plate, camera);
  if (!pose || !(pose->inverse().getTranslationVector()[2] > 0))
    return std::nullopt;
  double worst = 0;
  for (std::size_t i = 0; i < artwork.reference_points.size(); ++i) {
    cv::Point2d pixel;
    if (!project_plate_point(camera, *pose, plate_point(plate, artwork.reference_points[i]), pixel))
      return std::nullopt;
    worst = std::max(worst, std::hypot(pixel.x - detection.points[i].get_u(), pixel.y - detection.points[i].get_v()));
  }
  return worst;
}

}  // namespace

MarkerDetection load_desired_detection(const std::filesystem::path &path, const std::string &marker,
                                       const MarkerArtwork &artwork, const vpCameraParameters &camera)
{
  std::vector<DetectionRecord> records;
  try {
    records = load_detections(path);
  } catch (const std::exception &e) {
    throw std::runtime_error(std::string("--desired: ") + e.what());
  }
  const auto first = std::find_if(records.begin(), records.end(),
                                  [](const DetectionRecord &r) { return r.status == DetectionStatus::found; });
  if (first == records.end())
    throw std::runtime_error("--desired " + path.string() + ": no row with found = 1 among its " +
                             std::to_string(records.size()) +
                             " rows; record the marker where it should be with vservo detect first");
  const MarkerDetection desired = detection_of(*first);
  const std::optional<double> error = reprojection_error_px(desired, artwork, camera);
  if (!error || *error > kMaxReprojectionPx) {
    std::ostringstream why;
    if (error)
      why << "the best plate pose reprojects them " << *error << " px off";
    else
      why << "no pose of the plate with its front to the camera fits them";
    throw std::runtime_error("--desired " + path.string() + ": the points of frame " + first->frame +
                             " (its first found row) are not the " + marker + " marker seen from the front (" +
                             why.str() + "); was it written by vservo detect --marker " + marker + "?");
  }
  return desired;
}

}  // namespace vservo::cli
