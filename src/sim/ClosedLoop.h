#pragma once
// Closed-loop visual servoing in simulation: the camera on the PA10 sees the rendered
// marker, the detector finds its points, the image-Jacobian servo law moves the arm.
//
// Timing model (simulated, deterministic): step k starts at t = k dt with the marker at pose
// k of the motion and the image taken at the arm's current q. The detector needs tau
// seconds; the arm then has dt - tau to execute the step before the next image, so the
// velocity limits are checked over dt - tau (the mission's simple compensation).

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "features/MarkerDetection.h"
#include "features/MarkerDetector.h"
#include "robot/Pa10Model.h"
#include "robot/VelocityLimit.h"
#include "sim/MarkerTextures.h"
#include "sim/MotionFile.h"
#include "sim/SceneRenderer.h"

namespace vservo {

/// none: servo on the measured points only. feed_forward: also cancel the marker's own
/// image motion predicted over the next step, estimated from the last two detections minus
/// the image motion the arm's last step caused (Z dq). pose: estimate the marker's 6-D pose
/// from the detected points and the plate geometry, extrapolate it at constant velocity to
/// the next frame, and step the arm (inverse kinematics) to where that pose needs the camera
/// to see the marker as in the first frame.
enum class Prediction { none, feed_forward, pose };

std::vector<std::string> prediction_names();  ///< "none", "ff", "pose"
Prediction parse_prediction(const std::string &name);
std::string prediction_name(Prediction prediction);

enum class JointWeights { equal, sqrt_velocity, velocity };

std::vector<std::string> joint_weights_names();  ///< "velocity", "sqrt-velocity", "equal"
JointWeights parse_joint_weights(const std::string &name);

struct ClosedLoopOptions {
  /// 1 = the marker centre c; 2 = p1 and p3 (the diagonal: the widest baseline, fixes
  /// position, scale and in-plane rotation); 3 = p1, p2, p4 (an L spanning both plate axes,
  /// constrains all 6 camera degrees of freedom).
  int points = 3;
  double dt = 0.05;         ///< seconds per step (= per motion pose)
  double tau = 0.0;         ///< detection delay, 0 <= tau < dt
  Prediction predict = Prediction::none;
  bool joint_limit_avoidance = true;  ///< null-space gradient pushing the joints to mid-range
  double joint_limit_gain = 0.5;      ///< rad^2/s, gain of that gradient (see ClosedLoop.cpp)
  LimitMode limit = LimitMode::scale;
  /// How the servo step shares a motion among the joints: it minimises sum_i (dq_i / w_i)^2.
  /// equal: w_i = 1. The base joint (the slowest, 1.57 rad/s) then takes much of the camera's
  /// rotation; on the project's medium motion it saturated and the AprilTag loop lagged the
  /// tag's tilt until its fourth corner left the image. velocity (default): w_i = qd_max_i /
  /// qd_min, shares by the limits; it tracks the AprilTag there, but the fast wrist joints make
  /// large excursions and on the project's slow motion the colour loop drifts through the
  /// shoulder singularity (q2 = 0; 33.6 px RMS instead of 4.7). sqrt_velocity: w_i =
  /// sqrt(qd_max_i / qd_min), in between; it loses the AprilTag on the project's fast motion.
  JointWeights joint_weights = JointWeights::velocity;
  double z = 0.5;           ///< depth the image Jacobian assumes (metres)
  /// Singular-value damping of the servo law (px/rad, see ServoLaw.h). The marker's reference
  /// points are only ~0.1 m apart, so with 3 points the smallest singular values of Z are
  /// small and undamped steps saturate the joints: on the fast motion at dt = 0.1 s,
  /// damping 1 gives 225 px max error, 30 gives 52 px (3 points, colour marker).
  double damping = 30.0;
  double lost_decay = 0.5;  ///< per frame without the marker the last step shrinks by this factor
  double lost_px = 200;     ///< a true error above this counts as tracking lost
  JointVector start_q = pa10_start_configuration();  ///< the arm's configuration at step 0
};

/// The reference points used for `points` (indices into p1..p4 = 0..3, c = 4).
std::vector<int> servo_point_indices(int points);

struct ClosedLoopStep {
  int step = 0;
  double t = 0;
  bool found = false;
  double detect_ms = 0;         ///< measured wall time of the detector on this frame
  double err_max_px = 0;        ///< true error: exact projection vs target, worst used point
  double det_err_max_px = 0;    ///< detector error: detected vs exact projection (found only)
  JointVector q{};              ///< when the image was taken
  JointVector qd{};             ///< joint rates of the step executed during dt - tau (rad/s)
  double velocity_ratio = 0;    ///< max_i |qd_i| / limit_i of the executed step (<= 1)
  bool saturated = false;       ///< the requested step had to be limited
  double joint_margin = 0;      ///< min_i distance of q_i to its nearer limit / range_i (0..0.5)
  bool in_view = true;          ///< every used point's exact projection inside the image
  int unpainted_px = 0;         ///< view pixels the renderer left unpainted (SceneRenderer::unpainted_pixels)
};

struct ClosedLoopSummary {
  std::string marker;
  std::string motion;
  double dt = 0;
  double tau = 0;
  std::string predict;
  int points = 0;
  double max_err_px = 0;
  double rms_err_px = 0;
  int lost_frames = 0;
  /// No lost frame, every used point in the image and its true error <= lost_px throughout.
  bool tracked = true;
  bool joint_limit_avoidance = true;
  double max_velocity_ratio = 0;  ///< over all executed steps and joints (<= 1 by construction)
  double min_joint_margin = 0.5;  ///< smallest ClosedLoopStep::joint_margin
  int min_margin_joint = 0;       ///< 1..7
  double mean_detect_ms = 0;
};

struct ClosedLoopRun {
  std::vector<ClosedLoopStep> steps;
  ClosedLoopSummary summary;
};

/// What the loop saw at one step, for videos and displays (all pixel positions).
struct LoopFrame {
  int step = 0;
  const cv::Mat &image;
  const MarkerDetection &detection;
  std::vector<cv::Point2d> used_detected;  ///< empty when not found
  std::vector<cv::Point2d> targets;
  std::vector<cv::Point2d> exact;
};
using LoopObserver = std::function<void(const LoopFrame &)>;

/// Runs the loop over every pose of `motion`. Targets are the used points as detected in
/// the first frame (q0, first pose); throws when the marker is not found there.
ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, const ClosedLoopOptions &options,
                              const LoopObserver &observer = {});

/// The `--dt auto` rule: the smallest multiple of 0.05 s (the course's dt grid) with
/// dt >= 3 tau, so that the arm has at least two thirds of every step to move. With half
/// (dt >= 2 tau, the earlier rule) dt 0.05 s was chosen up to tau 25 ms: on the course's fast
/// motion the velocity limits then bind for whole stretches, the arm falls behind and at tau
/// 24 ms a corner of the textured marker leaves the view (4 frames lost). 3 tau allows dt
/// 0.05 s up to tau 16.7 ms; the loop tracks there with a max error within 19 % of tau 3 ms.
double dt_for_tau(double tau);

/// The detector's mean wall time (seconds) on `frames` rendered views of the motion's first
/// poses from q0, after one unmeasured warm-up call: the `--tau auto` estimate.
double measure_detection_time(const MarkerMotion &motion, SceneRenderer &renderer, MarkerDetector &detector,
                              int frames = 10);

}  // namespace vservo
