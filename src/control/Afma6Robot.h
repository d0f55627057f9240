// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// ViSP's simulated Afma6 gantry as a ServoRobot: vpSimulatorAfma6 (headless, constant sampling
// time, stepped by SynchronousSimulator) driven through the generic VpRobotActuator, planned on
// its own vpAfma6 model.

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/control/ServoRobot.h>

namespace vservo {

/// The Afma6 with its reference frame placed so that its camera, at the start configuration
/// (every joint at the middle of its range but joint 5, at 0.6 rad: the camera looks 34 deg off
/// the gantry's vertical), is at `world_T_camera`. Joints 1-3 are prismatic
/// (m), 4-6 revolute (rad). Their ranges are the simulator's; the planning model keeps 1e-3 off
/// each end and limits the prismatic joints to getMaxTranslationVelocity(), the others to
/// getMaxRotationVelocity() (vpSimulatorAfma6 itself scales a joint command at the rotation
/// limit on every joint, so within the model's limits the two agree).
ServoRobot make_afma6_robot(const vpHomogeneousMatrix &world_T_camera);

}  // namespace vservo
