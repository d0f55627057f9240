// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A free-flying camera that moves: ViSP's vpSimulatorCamera, without limits. The reference
// that shows what the arm's kinematics and limits cost; its model is FreeCameraModel.

#include <visp3/robot/vpSimulatorCamera.h>

#include <vservo/control/RobotActuator.h>

namespace vservo {

class FreeCamera final : public RobotActuator {
public:
  explicit FreeCamera(const vpHomogeneousMatrix &world_T_camera);

  /// `frame` must be vpRobot::CAMERA_FRAME.
  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override;
  RobotConfiguration getPosition() const override;

private:
  vpSimulatorCamera camera_;
};

}  // namespace vservo
