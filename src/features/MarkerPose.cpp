// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerPose.h>

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>

#include <vservo/camera/CameraProjection.h>
#include <vservo/camera/Undistortion.h>

namespace vservo {

namespace {

struct PoseCandidate {
  cv::Vec3d rvec, tvec;
  double rms_px = 0;
};

double reprojection_rms(const std::vector<cv::Point3d> &object, const std::vector<cv::Point2d> &image,
                        const cv::Matx33d &K, const cv::Vec3d &rvec, const cv::Vec3d &tvec)
{
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, K, cv::noArray(), projected);
  double sum = 0;
  for (std::size_t i = 0; i < image.size(); ++i)
    sum += std::pow(cv::norm(projected[i] - image[i]), 2);
  return std::sqrt(sum / static_cast<double>(image.size()));
}

// Levenberg-Marquardt on the reprojection error from (rvec, tvec).
PoseCandidate refined(const std::vector<cv::Point3d> &object, const std::vector<cv::Point2d> &image,
                      const cv::Matx33d &K, cv::Vec3d rvec, cv::Vec3d tvec)
{
  cv::solvePnPRefineLM(object, image, K, cv::noArray(), rvec, tvec);
  return {rvec, tvec, reprojection_rms(object, image, K, rvec, tvec)};
}

vpHomogeneousMatrix to_pose(const PoseCandidate &c)
{
  cv::Matx33d R;
  cv::Rodrigues(c.rvec, R);
  vpHomogeneousMatrix camera_T_marker;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned col = 0; col < 3; ++col)
      camera_T_marker[r][col] = R(static_cast<int>(r), static_cast<int>(col));
    camera_T_marker[r][3] = c.tvec[static_cast<int>(r)];
  }
  return camera_T_marker;
}

void from_pose(const vpHomogeneousMatrix &pose, cv::Vec3d &rvec, cv::Vec3d &tvec)
{
  cv::Matx33d R;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c)
      R(static_cast<int>(r), static_cast<int>(c)) = pose[r][c];
    tvec[static_cast<int>(r)] = pose[r][3];
  }
  cv::Rodrigues(R, rvec);
}

}  // namespace

std::optional<vpHomogeneousMatrix> marker_pose_from_detection(const MarkerDetection &detection,
                                                              const MarkerArtwork &artwork, const Plate &plate,
                                                              const vpCameraParameters &camera,
                                                              const std::optional<vpHomogeneousMatrix> &near)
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
  const cv::Matx33d K = camera_matrix(camera);
  // IPPE's two solutions, and SQPnP's: on a plate seen exactly face-on and square to the image
  // axes (the thin-line marker in the loop's first frame) OpenCV 4.6's IPPE returns rotation
  // vectors of 1e8 rad, whose refinement ends pixels off; SQPnP has no such case.
  std::vector<cv::Mat> rvecs, tvecs;
  cv::solvePnPGeneric(object, image, K, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
  std::vector<cv::Mat> sqpnp_r, sqpnp_t;
  cv::solvePnPGeneric(object, image, K, cv::noArray(), sqpnp_r, sqpnp_t, false, cv::SOLVEPNP_SQPNP);
  rvecs.insert(rvecs.end(), sqpnp_r.begin(), sqpnp_r.end());
  tvecs.insert(tvecs.end(), sqpnp_t.begin(), sqpnp_t.end());
  std::optional<PoseCandidate> best;
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    const cv::Vec3d r(rvecs[i]);
    if (!(cv::norm(r) < 10))  // a rotation vector beyond 3 turns (or not a number) is a solver failure
      continue;
    const PoseCandidate c = refined(object, image, K, r, cv::Vec3d(tvecs[i]));
    if (c.tvec[2] > 0 && std::isfinite(c.rms_px) && (!best || c.rms_px < best->rms_px))
      best = c;
  }
  if (!best)
    return std::nullopt;
  if (near) {
    cv::Vec3d rvec, tvec;
    from_pose(*near, rvec, tvec);
    const PoseCandidate tracked = refined(object, image, K, rvec, tvec);
    if (tracked.tvec[2] > 0 && tracked.rms_px <= best->rms_px + 0.1)
      return to_pose(tracked);
  }
  return to_pose(*best);
}

MarkerPoseFollower::MarkerPoseFollower(const MarkerArtwork &artwork, const Plate &plate, const vpCameraParameters &camera)
    : artwork_(artwork), plate_(plate), camera_(camera)
{
}

std::optional<vpHomogeneousMatrix> MarkerPoseFollower::update(const MarkerDetection &detection,
                                                              const vpHomogeneousMatrix &world_T_camera)
{
  const std::optional<vpHomogeneousMatrix> near =
      last_world_T_marker_ ? std::optional<vpHomogeneousMatrix>(world_T_camera.inverse() * *last_world_T_marker_)
                           : std::nullopt;
  const std::optional<vpHomogeneousMatrix> estimated =
      marker_pose_from_detection(detection, artwork_, plate_, camera_, near);
  last_world_T_marker_ = estimated ? std::optional<vpHomogeneousMatrix>(world_T_camera * *estimated) : std::nullopt;
  return estimated;
}

std::vector<double> point_depths(const vpHomogeneousMatrix &camera_T_marker, const std::vector<vpColVector> &points_in_marker,
                                 double fallback)
{
  std::vector<double> depths(points_in_marker.size(), fallback);
  for (std::size_t i = 0; i < points_in_marker.size(); ++i) {
    vpPoint p(points_in_marker[i][0], points_in_marker[i][1], points_in_marker[i][2]);
    p.track(camera_T_marker);
    if (p.get_Z() > 0)
      depths[i] = p.get_Z();
  }
  return depths;
}

std::vector<vpPoint> points_in_world(const vpHomogeneousMatrix &world_T_marker,
                                     const std::vector<vpColVector> &points_in_marker)
{
  std::vector<vpPoint> out;
  for (const vpColVector &p : points_in_marker) {
    const vpColVector w = world_T_marker * vpColVector({p[0], p[1], p[2], 1.0});
    out.emplace_back(w[0], w[1], w[2]);
  }
  return out;
}

}  // namespace vservo
