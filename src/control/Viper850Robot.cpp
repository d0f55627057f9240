// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/Viper850Robot.h>

#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/robot/vpViper850.h>

#include <vservo/control/SimulatedViSPArm.h>

namespace vservo {
namespace {

// The start: the simulator's rest position with the wrist raised, so that the camera looks
// ahead and down instead of straight down along joint 1's axis (a turn of the marker about the
// optical axis would then turn the base, whose range the simulator keeps to +-50 deg).
vpColVector start_configuration() { return {0, -M_PI / 2, M_PI, 0, 0.7, 0}; }
// rad kept free at each end of the joints' ranges (ViSPArmModel).
constexpr double kLimitMargin = 1e-3;

}  // namespace

ServoRobot make_viper850_robot(const vpHomogeneousMatrix &world_T_camera)
{
  return make_simulated_visp_arm<vpSimulatorViper850, vpViper850>(
      "Viper 850", start_configuration(), world_T_camera,
      [](vpSimulatorViper850 &simulator) { return simulator.getMaxRotationVelocity(); }, kLimitMargin);
}

}  // namespace vservo
