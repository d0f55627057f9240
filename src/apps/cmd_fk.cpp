// SPDX-License-Identifier: GPL-2.0-or-later
// vservo fk Q1..Q7: the camera frame in world for one joint configuration.

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "apps/Commands.h"
#include <vservo/core/NumberFormat.h>
#include <vservo/io/CommandLine.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/PoseConversion.h>

namespace vservo::cli {

int run_fk(const Arguments &args)
{
  CommandLine cl("fk", "Prints one line 'x y z roll pitch yaw' (metres, radians; R = Rz(roll) Ry(pitch) Rx(yaw))\n"
                       "of the camera frame in world for the joint angles Q1..Q7 in radians.");
  cl.positionals("Q", "seven joint angles in radians, each in " + valid::joint_angle_rad.text(), kPa10Joints);
  if (!cl.parse(args))
    return 0;
  const auto &values = cl.positional_values();
  if (values.size() != kPa10Joints)
    throw UsageError("fk: expected exactly 7 joint angles in radians, got " + std::to_string(values.size()));
  JointVector q{};
  for (int i = 0; i < kPa10Joints; ++i)
    q[i] = checked_number(values[i], valid::joint_angle_rad, "fk: joint angle Q" + std::to_string(i + 1));
  const XyzRpy pose = xyz_rpy_from_pose(world_T_camera(make_pa10_model(), q));
  for (const double value : pose)
    if (!std::isfinite(value))
      throw std::runtime_error("the computed camera pose is not finite; nothing was printed");
  // The shortest text that reads back as each double: a program that reads the line gets the pose.
  std::cout << shortest_number(pose[0]);
  for (std::size_t i = 1; i < pose.size(); ++i)
    std::cout << ' ' << shortest_number(pose[i]);
  std::cout << '\n';
  return 0;
}

}  // namespace vservo::cli
