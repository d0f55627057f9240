// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The servo loop, one for every robot and every image source. Each step runs the stages in
// order: acquire (an image, or the points' exact projections) -> detect -> vpFeaturePoint ->
// predict -> vpServo task step -> command the robot -> log. The robot (ServoRobot: its actuator
// and the kinematic model the step is planned on) and the image source (ImageSource.h) are
// plugged in; `vservo servo` runs it on the rendered scene (ClosedLoop.h), `vservo track` on
// exact projections with the course's one-step law (TrackingExperiment.h).
//
// Timing model: step k starts at t = k dt, when frame k is taken from the robot's current pose.
// The detector needs tau seconds; the robot then moves during dt - tau, and the next frame is
// taken. The servo step plans for the points' predicted positions at that next frame.

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/control/JointWeights.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/ServoRobot.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerPlate.h>
#include <vservo/features/ServoedPoints.h>
#include <vservo/loop/ImageSource.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/PoseConversion.h>

namespace vservo {

/// The depth Z each measured point's feature carries. fixed: the same Z for every point
/// (`z`, 0.5 m as the project's brief fixes it). pose: the marker's pose estimated from the detection and
/// the plate geometry. truth: the source's exact depth (a reference, not a method; a source
/// without truth falls back to `z`).
enum class DepthSource { fixed, pose, truth };

/// The servoed points in 3-D that the prediction extrapolates and the step is planned on.
/// pose: the plate points placed by the marker pose estimated from the detection (the four
/// reference points and the plate geometry, src/features/MarkerPose). features: the feature points
/// back-projected to their depth Z. With the fixed depth, the features of a plate seen at an
/// angle back-project to a flat, distorted copy of it that no camera pose sees as the first
/// frame did; a step planned to convergence on that model turns the camera the wrong way (the
/// free camera loses the marker on the project's fast motion), so pose is the default.
enum class PointModel { pose, features };

/// When a run counts as lost. watch (`vservo servo`): every frame is run; the run is not
/// tracked when a frame lost the marker, a servoed point's exact projection was outside the
/// image when the frame was taken, or its true error exceeded `lost_px`. stop (the course's
/// experiment, `vservo track`): the run stops after the first step where a point was behind the
/// camera (that step makes no move), a point was still outside the image after the move, or the
/// error before the move exceeded `lost_px`; a point that leaves the image only until the
/// robot's answer in the same step does not count.
enum class LostRule { watch, stop };

struct ServoLoopOptions {
  /// The camera the loop believes it has (its calibration, a lens distortion included):
  /// measured pixels become features and marker poses through it. Not set (0 x 0) is refused.
  CameraModel camera;
  double dt = 0.05;             ///< seconds per step (= per frame)
  double tau = 0.0;             ///< detection delay, 0 <= tau < dt
  bool tau_per_frame = false;   ///< each frame's measured detection time is its delay (then `tau` is unused)
  RobotKind robot = RobotKind::pa10;  ///< the robot's name in the summary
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
  LostRule lost_rule = LostRule::watch;
  /// The desired features in pixels (the loop's camera), one per servoed point in order; empty:
  /// the points as measured in the first frame (which must find them).
  std::vector<cv::Point2d> desired;
};

/// Throws std::invalid_argument naming the option that is out of its range.
void check_loop_options(const ServoLoopOptions &options);

/// One step of the loop. Truth fields (err_*, in_*) need the source's truth: without it the
/// errors are not a number and the flags true.
struct LoopStep {
  int step = 0;
  double t = 0;                 ///< k dt: when the frame was taken
  bool found = false;           ///< the servoed points were measured (detected, or projected and not dropped)
  double detect_ms = 0;         ///< measured wall time of the detector on this frame (0 without a detector)
  double tau_ms = 0;            ///< the delay this step's move waited for
  int unpainted_px = 0;         ///< view pixels the renderer left unpainted (SceneRenderer::unpainted_pixels)
  /// True error when the frame was taken: the worst servoed point's exact projection against
  /// its exact target (the first frame's); +infinity when a point is behind the camera.
  double err_max_px = 0;
  /// The same after the robot's move, the marker still where the frame saw it; not a number
  /// when a point is then behind the camera, or the step made no move (LostRule::stop).
  double err_after_max_px = 0;
  double det_err_max_px = 0;    ///< measurement error: measured vs exact projection (found only, else not a number)
  bool in_front = true;         ///< every servoed point in front of the camera when the frame was taken
  bool in_view = true;          ///< every servoed point's exact projection inside the image then
  bool in_view_after = true;    ///< the same after the move
  /// The robot's joints when the frame was taken and after the step's move (not a number for
  /// the joints a robot lacks: all of them for the free camera).
  JointVector q_at_image{};
  JointVector q_after_move{};
  XyzRpy tool_after{};          ///< the tool (end effector) pose in world after the move (the camera's for a free camera)
  XyzRpy camera_after{};        ///< the camera pose in world after the move
  JointVector qd{};             ///< joint rates executed during dt - tau (not a number for the free camera)
  /// The camera twist in the camera frame (vx, vy, vz in m/s, wx, wy, wz in rad/s) of the
  /// executed velocity: cVe eJe qd for an arm (at the configuration of the frame), the free
  /// camera's own twist.
  std::array<double, 6> camera_twist{};
  double velocity_ratio = 0;    ///< max_i |v_i| / limit_i of the executed velocity (<= 1)
  /// The same of the step the law asked for, before StepLimit::scale or clamp shaped it (0 when lost).
  double requested_velocity_ratio = 0;
  bool saturated = false;       ///< a velocity or position limit shaped the step
  double joint_margin = 0.5;    ///< at q_at_image: min_i distance of q_i to its nearer limit / range_i (0..0.5)
  int margin_joint = 0;         ///< the joint i of joint_margin, 1..7 (0 for the free camera)
  bool lost = false;            ///< LostRule::stop: this step lost the tracking (see LoopSummary::lost_reason)
};

struct LoopSummary {
  std::string marker;           ///< the detector's name; empty for exact projections
  std::string motion;           ///< the source's name
  std::string robot;
  double dt = 0;
  double tau = 0;               ///< seconds; the mean of the frames' delays for tau_per_frame
  std::string predict;
  int points = 0;
  double max_err_px = 0;        ///< over the steps (not a number without truth)
  double rms_err_px = 0;        ///< sqrt(mean err_max_px^2) over the steps with every point in front
  /// The same over the steps after the first kSettlingSteps (LoopMetrics.h: a start at full speed holds an error
  /// that no prediction avoids); not a number for a run that has no such step.
  double rms_err_px_after_settling = 0;
  double max_err_after_px = 0;  ///< over the steps where it is a number
  int lost_frames = 0;
  int saturated_steps = 0;
  /// See LostRule: no step lost the tracking.
  bool tracked = true;
  std::string lost_reason;      ///< LostRule::stop: why and at which pose, when not tracked
  bool joint_limit_avoidance = true;
  double max_velocity_ratio = 0;  ///< over all executed steps and joints (<= 1 by construction)
  double min_joint_margin = 0.5;  ///< smallest LoopStep::joint_margin
  int min_margin_joint = 0;       ///< 1..7 (0 for the free camera)
  double mean_detect_ms = 0;
};

struct LoopRun {
  std::vector<LoopStep> steps;
  LoopSummary summary;
  /// The desired features in pixels (the first frame's measured points, or ServoLoopOptions::
  /// desired), and the exact projections of the same points in the first frame (empty without
  /// truth), in ServoedPoints order.
  std::vector<cv::Point2d> targets;
  std::vector<cv::Point2d> exact_targets;
  RobotLimits limits;  ///< of the robot's degrees of freedom (its joints, or the free camera's unbounded twist)
};

/// What the loop saw at one step, for videos and displays (all pixel positions).
struct LoopFrame {
  int step = 0;
  const cv::Mat &image;                    ///< empty for a source without images
  const MarkerDetection &detection;        ///< not found for a source without images
  std::vector<cv::Point2d> used_detected;  ///< the servoed points as measured; empty when not found
  std::vector<cv::Point2d> targets;
  std::vector<cv::Point2d> exact;          ///< empty without truth
  const LoopStep &record;                  ///< the step's record (its velocities, its twist)
};
using LoopObserver = std::function<void(const LoopFrame &)>;

/// The detector of a source's images, and the marker it finds: its artwork and plate, from
/// which the marker pose (DepthSource::pose, PointModel::pose) is estimated.
struct LoopDetector {
  MarkerDetector &detector;
  const MarkerArtwork &artwork;
  const Plate &plate;
};

class ServoLoop {
public:
  /// `detector` is needed when the source gives images (and then `points` must have their
  /// detection indices); the desired features are set from `options.desired` or the first
  /// frame. Everything handed in must outlive the loop. Throws std::invalid_argument on bad
  /// options or a robot without its model or actuator.
  ServoLoop(ImageSource &source, ServoRobot &robot, const ServoedPoints &points, const ServoLoopOptions &options,
            std::optional<LoopDetector> detector = std::nullopt);
  ~ServoLoop();
  ServoLoop(const ServoLoop &) = delete;
  ServoLoop &operator=(const ServoLoop &) = delete;

  /// Runs one step on the source's next frame and records it. Returns whether the run goes
  /// on: false when the source has ended (nothing is done then, and on every later call) or
  /// when LostRule::stop lost the tracking at this step (recorded). The first step throws
  /// std::runtime_error when the first frame does not measure the points and no desired
  /// features were given.
  bool step(const LoopObserver &observer = {});

  /// The steps so far, their summary, the targets and the robot's limits.
  LoopRun run() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Runs `loop` until its source ends (or LostRule::stop ends it): ServoLoop::step until false.
LoopRun run_servo_loop(ServoLoop &loop, const LoopObserver &observer = {});

}  // namespace vservo
