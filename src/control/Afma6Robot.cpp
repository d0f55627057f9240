// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/Afma6Robot.h>

#include <visp3/robot/vpAfma6.h>
#include <visp3/robot/vpSimulatorAfma6.h>

#include <vservo/control/SimulatedViSPArm.h>

namespace vservo {
namespace {

// Every joint in the middle of its range but the wrist's joint 5, at 0.6 rad: the camera looks
// 34 deg off the gantry's vertical, as the Viper's looks ahead and down. In the middle of joint
// 5's range (1.19 rad) the camera looks nearly level; a pan then turns joints 4 and 6 against
// each other until joint 6 (+-91 deg) runs out, and the loop falls far behind the marker (ctest
// servo_afma6 and `make servo-matrix` run it from here).
vpColVector start_configuration(const vpAfma6 &kinematics)
{
  vpColVector q = (kinematics.getJointMin() + kinematics.getJointMax()) * 0.5;
  q[4] = 0.6;
  return q;
}
// Kept free at each end of the joints' ranges (ViSPArmModel), m or rad.
constexpr double kLimitMargin = 1e-3;

// vpSimulatorAfma6 saturates the joint velocities of a command at these (m/s, then rad/s).
vpColVector joint_velocity_limits(vpSimulatorAfma6 &simulator)
{
  vpColVector limits(6);
  for (unsigned int i = 0; i < 6; ++i)
    limits[i] = i < 3 ? simulator.getMaxTranslationVelocity() : simulator.getMaxRotationVelocity();
  return limits;
}

}  // namespace

ServoRobot make_afma6_robot(const vpHomogeneousMatrix &world_T_camera)
{
  return make_simulated_visp_arm<vpSimulatorAfma6, vpAfma6>("Afma6", start_configuration(vpAfma6()), world_T_camera,
                                                           joint_velocity_limits, kLimitMargin);
}

}  // namespace vservo
