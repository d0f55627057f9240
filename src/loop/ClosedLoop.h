#pragma once
// Closed-loop visual servoing in simulation: the robot's camera sees the rendered marker, the
// detector finds its points, they become vpFeaturePoints, a vpServo task moves the robot.
//
// Timing model (simulated): step k starts at t = k dt with the marker at pose k of the motion
// and the image taken from the robot's current pose. The detector needs tau seconds; the robot
// then moves during dt - tau, and the next image is taken. The servo step plans for the
// points' predicted positions at that next image.

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {

/// The depth Z each detected point's feature carries. fixed: the same Z for every point
/// (`z`, 0.5 m as in the mission). pose: the marker's pose estimated from the detection and
/// the plate geometry. truth: the simulation's exact depth (a reference, not a method).
enum class DepthSource { fixed, pose, truth };

std::vector<std::string> depth_source_names();  ///< "z", "pose", "true"
DepthSource parse_depth_source(const std::string &name);

/// The servoed points in 3-D that the prediction extrapolates and the step is planned on.
/// pose: the plate points placed by the marker pose estimated from the detection (the four
/// reference points and the plate geometry, src/features/MarkerPose). features: the feature points
/// back-projected to their depth Z. With the fixed depth, the features of a plate seen at an
/// angle back-project to a flat, distorted copy of it that no camera pose sees as the first
/// frame did; a step planned to convergence on that model turns the camera the wrong way (the
/// free camera loses the marker on the project's fast motion), so pose is the default.
enum class PointModel { pose, features };

std::vector<std::string> point_model_names();  ///< "pose", "features"
PointModel parse_point_model(const std::string &name);

/// How the servo step shares a motion among the joints: it has the least sum (qd_i / w_i)^2.
/// equal: w_i = 1. velocity: w_i = qd_max_i / qd_min (by how fast each joint can move).
/// sqrt_velocity: the square root of that.
enum class JointWeights { equal, sqrt_velocity, velocity };

std::vector<std::string> joint_weights_names();  ///< "velocity", "sqrt-velocity", "equal"
JointWeights parse_joint_weights(const std::string &name);

struct ClosedLoopOptions {
  /// The camera the loop believes it has (its calibration): the detected points become
  /// features and marker poses through these intrinsics. Its image size must be the
  /// renderer's; the renderer's camera, the true one, gives the exact projections and errors.
  /// Not set (0 x 0) is refused: course_camera() is the course's.
  CameraModel camera;
  /// 1 = the marker centre c; 2 = p1 and p3 (the diagonal); 3 = p1, p2, p4 (an L spanning
  /// both plate axes); 4 = p1..p4. Three corners of the square plate lie on the circle through
  /// all four, and the camera's optical centre is close to the cylinder standing on that circle,
  /// where the 3-point task is singular: its weakest direction barely moves the image
  /// (docs/closed_loop.md gives the singular values and the command that prints them). The
  /// fourth point removes that singularity, so it is the default.
  int points = 4;
  double dt = 0.05;             ///< seconds per step (= per motion pose)
  double tau = 0.0;             ///< detection delay, 0 <= tau < dt
  bool tau_per_frame = false;   ///< each frame's measured detection time is its delay (then `tau` is unused)
  RobotKind robot = RobotKind::pa10;
  Prediction predict = Prediction::feed_forward;
  /// The depth of the features, which vpServo's interaction matrix is evaluated with.
  DepthSource depth = DepthSource::fixed;
  double z = 0.5;               ///< metres, for DepthSource::fixed: the image Jacobian's depth
  PointModel model = PointModel::pose;
  JointWeights joint_weights = JointWeights::equal;
  /// The servo step (gain, task evaluations, damping, limits, joint-limit avoidance); its
  /// weights are set from `joint_weights`.
  ServoStepOptions step;
  double lost_decay = 0.5;      ///< per frame without the marker the last velocity shrinks by this factor
  double lost_px = 200;         ///< a true error above this counts as tracking lost
  JointVector start_q = pa10_start_configuration();  ///< the arm's configuration at step 0
};

/// The reference points used for `points` (indices into p1..p4 = 0..3, c = 4).
std::vector<int> servo_point_indices(int points);

/// The servoed points for `points` in the plate frame (metres, z = 0), and their names (p1..p4, c).
std::vector<vpColVector> servo_plate_points(const MarkerArtwork &artwork, const Plate &plate, int points);
std::vector<std::string> servo_point_names(int points);

struct ClosedLoopStep {
  int step = 0;
  double t = 0;
  bool found = false;
  double detect_ms = 0;         ///< measured wall time of the detector on this frame
  double err_max_px = 0;        ///< true error: exact projection vs target, worst used point
  double det_err_max_px = 0;    ///< detector error: detected vs exact projection (found only)
  JointVector q{};              ///< when the image was taken (not a number for the free camera)
  JointVector qd{};             ///< joint rates executed during dt - tau (not a number for the free camera)
  double velocity_ratio = 0;    ///< max_i |qd_i| / limit_i of the executed step (<= 1)
  bool saturated = false;       ///< a velocity or position limit shaped the step
  double joint_margin = 0.5;    ///< min_i distance of q_i to its nearer limit / range_i (0..0.5)
  int margin_joint = 0;         ///< the joint i of joint_margin, 1..7 (0 for the free camera)
  bool in_view = true;          ///< every used point's exact projection inside the image
  double tau_ms = 0;            ///< the delay this step's move waited for
  int unpainted_px = 0;         ///< view pixels the renderer left unpainted (SceneRenderer::unpainted_pixels)
};

struct ClosedLoopSummary {
  std::string marker;
  std::string motion;
  std::string robot;
  double dt = 0;
  double tau = 0;               ///< seconds; the mean of the frames' delays for tau_per_frame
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
  int min_margin_joint = 0;       ///< 1..7 (0 for the free camera)
  double mean_detect_ms = 0;
};

struct ClosedLoopRun {
  std::vector<ClosedLoopStep> steps;
  ClosedLoopSummary summary;
  /// The desired features in pixels, the used points as detected in the first frame, and the
  /// exact projections of the same points there (the renderer's camera), in servo_point_names order.
  std::vector<cv::Point2d> targets;
  std::vector<cv::Point2d> exact_targets;
  RobotLimits limits;  ///< of the robot's degrees of freedom (its joints, or the free camera's unbounded twist)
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

/// Runs the loop over every pose of `motion`. The desired features are the used points as
/// detected in the first frame (q0, first pose); throws when the marker is not found there.
ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, const ClosedLoopOptions &options,
                              const LoopObserver &observer = {});

/// The same loop driving `robot` (any actuator with its kinematic model, e.g. a ViSP vpRobot
/// through VpRobotActuator) instead of the one `options.robot` names; `options.robot` still
/// names it in the summary and `options.start_q` is unused.
ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, ServoRobot &robot, const ClosedLoopOptions &options,
                              const LoopObserver &observer = {});

/// The `--dt auto` rule: the smallest multiple of 0.05 s (the course's dt grid) with
/// dt >= 3 tau, so that the arm has at least two thirds of every step to move.
double dt_for_tau(double tau);

/// The `--tau auto` estimate (seconds): the detector's mean wall time in the mode the loop
/// uses it, tracking from the previous frame's detection, on views of `motion` taken from
/// where a camera that follows the marker perfectly would be (the first frame's
/// camera-to-marker pose kept). Up to `frames` consecutive pairs spread over the motion, each
/// frame pair's first detection unmeasured.
double measure_detection_time(const MarkerMotion &motion, SceneRenderer &renderer, MarkerDetector &detector,
                              int frames = 20);

}  // namespace vservo
