// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The planning side of a robot: its kinematics at any configuration. A model holds no state,
// so a planner tries configurations on it without moving anything; the robot that moves is a
// RobotActuator. Concrete models are plain copyable values.

#include <utility>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/robot/vpRobot.h>
#include <visp3/vs/vpServo.h>

#include <vservo/robot/RobotLimits.h>

namespace vservo {

/// Where a robot is: an arm's joint positions (vpRobot::JOINT_STATE); a free-flying camera,
/// which has no joints, is where its pose says.
struct RobotConfiguration {
  vpColVector joints;                  ///< empty for a free-flying camera
  vpHomogeneousMatrix world_T_camera;  ///< a free-flying camera's pose; unused by an arm's model

  RobotConfiguration() = default;
  RobotConfiguration(vpColVector joint_positions, const vpHomogeneousMatrix &pose)
      : joints(std::move(joint_positions)), world_T_camera(pose)
  {
  }
  // ViSP 3.5 copies a vpColVector with memcpy even when it is empty, from a null pointer (UB the
  // sanitizer build rejects); a free camera's configuration has no joints, so its copy skips them.
  RobotConfiguration(const RobotConfiguration &other)
      : joints(other.joints.size() == 0 ? vpColVector() : other.joints), world_T_camera(other.world_T_camera)
  {
  }
  RobotConfiguration &operator=(const RobotConfiguration &other)
  {
    if (this != &other) {
      if (other.joints.size() == 0)
        joints.clear();
      else
        joints = other.joints;
      world_T_camera = other.world_T_camera;
    }
    return *this;
  }
  RobotConfiguration(RobotConfiguration &&) = default;
  RobotConfiguration &operator=(RobotConfiguration &&) = default;
};

/// The kinematic state at one configuration, computed once and read as often as needed.
struct RobotState {
  RobotConfiguration configuration;
  vpHomogeneousMatrix world_T_camera;
  vpHomogeneousMatrix world_T_end_effector;  ///< the tool flange of an arm; the camera for a free camera
  vpVelocityTwistMatrix cVe;                 ///< identity for a free camera
  vpMatrix eJe;                              ///< identity for a free camera
};

/// Where a velocity held for a while takes a robot, and the velocity that took it there.
struct RobotMotion {
  RobotConfiguration to;
  vpColVector executed;  ///< the velocity executed, after the robot's saturation and position stops
};

class RobotModel {
public:
  virtual ~RobotModel() = default;

  /// vpServo::EYEINHAND_L_cVe_eJe for an arm, vpServo::EYEINHAND_CAMERA for a free camera.
  virtual vpServo::vpServoType servo_type() const = 0;
  /// The frame velocities are given in: vpRobot::JOINT_STATE (joint rates) for an arm,
  /// vpRobot::CAMERA_FRAME (the camera twist) for a free camera.
  virtual vpRobot::vpControlFrameType velocity_frame() const = 0;
  /// Number of commanded degrees of freedom (an arm's joints, or the 6 of a camera twist).
  virtual unsigned int dof() const = 0;
  virtual const RobotLimits &limits() const = 0;

  virtual RobotState state_at(const RobotConfiguration &configuration) const = 0;

  /// Where `velocity` held for `duration` seconds takes the robot from `from`, as the robot
  /// executes it (a request beyond a velocity limit scaled down as a whole, a joint stopped
  /// at its position limit; a free camera has neither).
  virtual RobotMotion moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const = 0;

  /// The constant velocity that takes the robot from `from` to `to` in `duration` seconds:
  /// the joint difference over time for an arm, the logarithm of the relative pose for a
  /// free camera.
  virtual vpColVector velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                                       double duration) const = 0;
};

}  // namespace vservo
