#pragma once
// The closed loop's control law for one frame: from the detected points (or none) to the
// joint step the arm executes during dt - tau. It is separate from rendering and detection
// so the same law can be driven by any measurement (the soak test feeds it noisy exact
// projections for 100,000 steps).

#include <optional>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "robot/Pa10Model.h"
#include "sim/ClosedLoop.h"

namespace vservo {

struct ServoCommand {
  JointVector dq{};        ///< joint step over dt - tau, within every limit
  bool saturated = false;  ///< the requested step had to be limited
};

class ServoController {
public:
  /// `targets` are the used points' wanted pixel positions (the first frame's detections);
  /// `marker_points` the same points in the marker frame (metres), needed by Prediction::pose.
  ServoController(const ClosedLoopOptions &options, std::vector<cv::Point2d> targets,
                  std::vector<vpColVector> marker_points = {});

  /// The step for the arm at `q` given this frame's detected points (same order as the
  /// targets). With the marker found: the damped image-Jacobian step toward the targets, plus
  /// the feed-forward of the marker's own image motion and the null-space joint-limit
  /// gradient when enabled. Not found: the last step, shrunk by lost_decay (no jump).
  /// Prediction::pose uses `camera_T_marker` (the marker pose estimated from this frame)
  /// instead: the first call's pose is the camera-to-marker pose to keep; each step sends the
  /// camera where the constant-velocity extrapolation of the marker's world pose needs it at
  /// the next frame. Without a pose estimate it falls back to the image step.
  ServoCommand found(const JointVector &q, const std::vector<cv::Point2d> &detected,
                     const std::optional<vpHomogeneousMatrix> &camera_T_marker = std::nullopt);
  ServoCommand lost(const JointVector &q);

private:
  ServoCommand limited(const JointVector &q, const JointVector &dq);
  vpColVector weights() const;
  /// Damped, weighted image-Jacobian step moving the points `at` by `wanted` (plus the
  /// joint-limit gradient); Z receives the image-to-joint Jacobian used.
  JointVector image_step(const JointVector &q, const std::vector<cv::Point2d> &at,
                         const std::vector<cv::Point2d> &wanted, vpMatrix &Z) const;
  /// Pixels of the marker points for the arm at q and the marker at world_T_marker.
  std::vector<cv::Point2d> projected(const JointVector &q, const vpHomogeneousMatrix &world_T_marker) const;
  double worst_target_distance(const std::vector<cv::Point2d> &points) const;
  ServoCommand pose_command(const JointVector &q, const vpHomogeneousMatrix &camera_T_marker);

  ClosedLoopOptions options_;
  Pa10Model model_;
  std::vector<cv::Point2d> targets_;
  std::vector<vpColVector> marker_points_;
  double move_time_;
  // For the feed-forward: the previous frame's detected points and the image motion its step
  // was predicted to cause (Z dq), valid only after a frame with the marker found.
  std::vector<cv::Point2d> previous_points_;
  vpColVector previous_arm_motion_;
  JointVector last_dq_{};
  // For the pose prediction: the camera-to-marker pose of the first frame (inverted) and the
  // marker's world pose estimated in the previous frame (none after a lost frame).
  std::optional<vpHomogeneousMatrix> marker_T_camera_wanted_;
  std::optional<vpHomogeneousMatrix> previous_world_T_marker_;
};

}  // namespace vservo
