#pragma once
// The robot a visual-servoing loop drives, in ViSP's robot style: a velocity is applied for a
// duration, then the camera pose is read back. The loop and the controller never know which
// robot it is; the PA10 and a free-flying camera implement it.

#include <memory>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/vs/vpServo.h>

#include <vservo/robot/RobotLimits.h>

namespace vservo {

class ServoRobot {
public:
  virtual ~ServoRobot() = default;

  /// An independent copy in the same state: the controller plans a step by moving a copy.
  virtual std::unique_ptr<ServoRobot> clone() const = 0;

  /// vpServo::EYEINHAND_L_cVe_eJe for an arm, vpServo::EYEINHAND_CAMERA for a free camera.
  virtual vpServo::vpServoType servo_type() const = 0;

  /// Number of commanded degrees of freedom (7 joints, or the 6 of a camera twist).
  virtual unsigned int dof() const = 0;

  /// world_T_camera.
  virtual vpHomogeneousMatrix camera_pose() const = 0;

  /// world_T_end_effector: the tool flange of an arm; the camera itself for a free camera.
  virtual vpHomogeneousMatrix end_effector_pose() const = 0;

  /// cVe and eJe for vpServo at the current state (both identity for the free camera).
  virtual vpVelocityTwistMatrix cVe() const = 0;
  virtual vpMatrix eJe() const = 0;

  virtual const RobotLimits &limits() const = 0;

  /// The configuration the limits refer to (joint angles; empty for the free camera).
  virtual vpColVector positions() const = 0;

  /// Applies `velocity` (joint rates, or the camera twist in the camera frame) for `duration`
  /// seconds. A request beyond a velocity limit is scaled down as a whole (vpRobot's
  /// saturation); a joint stops at its position limit. Returns the velocity executed.
  virtual vpColVector set_velocity(const vpColVector &velocity, double duration) = 0;

  /// The constant velocity that takes this robot to the state of `other` (a robot of the same
  /// kind) in `duration` seconds: the joint difference over time for an arm, the logarithm of
  /// the relative pose for a free camera.
  virtual vpColVector velocity_to(const ServoRobot &other, double duration) const = 0;
};

}  // namespace vservo
