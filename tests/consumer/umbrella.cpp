// SPDX-License-Identifier: GPL-2.0-or-later
// Links vservo::vservo only: the free-flying camera of module control, moved 0.1 m along its
// optical axis (0.1 m/s for 1 s), must end exactly there; seen through its RobotActuator base it
// must still be a FreeCamera (dynamic_cast across the library boundary, so a shared build's type
// information is exported).

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/control/FreeCamera.h>

int main()
{
  try {
    const std::unique_ptr<vservo::RobotActuator> actuator = std::make_unique<vservo::FreeCamera>(vpHomogeneousMatrix());
    vpColVector twist(6, 0.0);
    twist[2] = 0.1;
    actuator->setVelocity(vpRobot::CAMERA_FRAME, twist, 1.0);
    const vpHomogeneousMatrix pose = actuator->getPosition().world_T_camera;
    const double error = std::hypot(pose[0][3], pose[1][3], pose[2][3] - 0.1);
    std::printf("free camera moved to (%.6f, %.6f, %.6f) m\n", pose[0][3], pose[1][3], pose[2][3]);
    if (error > 1e-12) {
      std::fprintf(stderr, "vservo_umbrella_consumer: the camera is %g m from (0, 0, 0.1)\n", error);
      return 1;
    }
    if (dynamic_cast<const vservo::FreeCamera *>(actuator.get()) == nullptr) {
      std::fprintf(stderr, "vservo_umbrella_consumer: the actuator is not a FreeCamera\n");
      return 1;
    }
    return 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "vservo_umbrella_consumer: error: %s\n", e.what());
    return 1;
  }
}
