#include "sim/MarkerPose.h"

#include <vector>

#include <opencv2/calib3d.hpp>

#include "sim/UndistortedPoints.h"

namespace vservo {

std::optional<vpHomogeneousMatrix> marker_pose_from_detection(const MarkerDetection &detection,
                                                              const MarkerArtwork &artwork, const Plate &plate,
                                                              const vpCameraParameters &camera)
{
  if (!detection.found || detection.points.size() != 4 || artwork.reference_points.size() != 4)
    return std::nullopt;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < 4; ++i) {
    const vpColVector p = plate_point(plate, artwork.reference_points[i]);
    object.emplace_back(p[0], p[1], 0.0);
    image.push_back(undistorted_pixel(camera, cv::Point2d(detection.points[i].get_u(), detection.points[i].get_v())));
  }
  const cv::Matx33d K(camera.get_px(), 0, camera.get_u0(), 0, camera.get_py(), camera.get_v0(), 0, 0, 1);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE) ||
      !(tvec[2] > 0))
    return std::nullopt;
  // IPPE is closed-form from the homography; Levenberg-Marquardt then minimises the
  // reprojection error itself.
  cv::solvePnPRefineLM(object, image, K, cv::noArray(), rvec, tvec);
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  vpHomogeneousMatrix camera_T_marker;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c)
      camera_T_marker[r][c] = R(static_cast<int>(r), static_cast<int>(c));
    camera_T_marker[r][3] = tvec[static_cast<int>(r)];
  }
  return camera_T_marker;
}

}  // namespace vservo
