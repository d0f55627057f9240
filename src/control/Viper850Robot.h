// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// ViSP's simulated Viper 850 as a ServoRobot: vpSimulatorViper850 (headless, constant sampling
// time, stepped by SynchronousSimulator) driven through the generic VpRobotActuator, planned on
// its own vpViper850 model.

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/control/ServoRobot.h>

namespace vservo {

/// The Viper with its reference frame placed so that its camera, at the start configuration
/// (the simulator's rest position with the wrist raised to 0.7 rad: the camera looks ahead and
/// 41 deg down), is at `world_T_camera`. Joint ranges and the 0.7 rad/s velocity limit are the
/// simulator's; the planning model keeps 1e-3 rad off each end of the ranges.
ServoRobot make_viper850_robot(const vpHomogeneousMatrix &world_T_camera);

}  // namespace vservo
