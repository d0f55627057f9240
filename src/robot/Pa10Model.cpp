// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/Pa10Model.h>

#include <vservo/robot/PoseConversion.h>

namespace vservo {
namespace {

vpHomogeneousMatrix transform(const vpRotationMatrix &R, double x, double y, double z)
{
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), R);
}

vpRotationMatrix rows(double r00, double r01, double r02, double r10, double r11, double r12, double r20,
                      double r21, double r22)
{
  vpRotationMatrix R;
  R[0][0] = r00; R[0][1] = r01; R[0][2] = r02;
  R[1][0] = r10; R[1][1] = r11; R[1][2] = r12;
  R[2][0] = r20; R[2][1] = r21; R[2][2] = r22;
  return R;
}

RobotLimits pa10_limits()
{
  const std::array<double, kPa10Joints> position_deg{180, 94, 180, 143, 270, 120, 360};
  const std::array<double, kPa10Joints> velocity_deg{90, 94, 180, 143, 270, 120, 360};
  RobotLimits limits{vpColVector(kPa10Joints), vpColVector(kPa10Joints), vpColVector(kPa10Joints)};
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    limits.position_max[i] = deg_to_rad(position_deg[i]);
    limits.position_min[i] = -limits.position_max[i];
    limits.velocity_max[i] = deg_to_rad(velocity_deg[i]);
  }
  return limits;
}

}  // namespace

Pa10Model make_pa10_model()
{
  // The two axis permutations that alternate along the arm.
  const vpRotationMatrix yzx = rows(0, 1, 0, 0, 0, 1, 1, 0, 0);
  const vpRotationMatrix zxy = rows(0, 0, 1, 1, 0, 0, 0, 1, 0);
  const vpRotationMatrix identity;

  Pa10Model model;
  model.world_T_base = pose_from_xyz_rpy({0, 0, 0.815, deg_to_rad(-90), 0, 0});
  model.joint_offset = {transform(identity, 0, 0, 0.211), transform(yzx, 0, 0, 0.105),
                        transform(zxy, 0.45, 0, 0),       transform(yzx, 0, 0, 0),
                        transform(zxy, 0.5, 0, 0),        transform(yzx, 0, 0, 0),
                        transform(rotation_from_rpy(0, deg_to_rad(90), 0), 0.08, 0, 0)};
  model.tool_T_camera = transform(identity, 0, 0, 0.055);
  model.limits = pa10_limits();
  return model;
}

JointVector pa10_start_configuration() { return {0, -0.65, 0, 1.80, 0, 0.42, 0}; }

}  // namespace vservo
