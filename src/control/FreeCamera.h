#pragma once
// A free-flying camera as a ServoRobot: ViSP's vpSimulatorCamera, without joints and without
// limits. The reference that shows what the arm's kinematics and limits cost.

#include <visp3/robot/vpSimulatorCamera.h>

#include <vservo/control/ServoRobot.h>

namespace vservo {

class FreeCamera final : public ServoRobot {
public:
  explicit FreeCamera(const vpHomogeneousMatrix &world_T_camera);

  std::unique_ptr<ServoRobot> clone() const override;
  vpServo::vpServoType servo_type() const override { return vpServo::EYEINHAND_CAMERA; }
  unsigned int dof() const override { return 6; }
  vpHomogeneousMatrix camera_pose() const override;
  vpHomogeneousMatrix end_effector_pose() const override { return camera_pose(); }
  vpVelocityTwistMatrix cVe() const override { return {}; }
  vpMatrix eJe() const override;
  const RobotLimits &limits() const override { return limits_; }
  vpColVector positions() const override { return {}; }
  vpColVector set_velocity(const vpColVector &velocity, double duration) override;
  vpColVector velocity_to(const ServoRobot &other, double duration) const override;

private:
  // vpSimulatorCamera::get_eJe is not const.
  mutable vpSimulatorCamera camera_;
  RobotLimits limits_;
};

}  // namespace vservo
