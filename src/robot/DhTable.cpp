// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/DhTable.h>

#include <vservo/robot/PoseConversion.h>

namespace vservo {

DhModel make_pa10_dh_model()
{
  const double quarter = deg_to_rad(90);
  DhModel model;
  model.rows = {DhRow{0.316, 0, -quarter, 0}, DhRow{0, 0, quarter, 0},   DhRow{0.45, 0, -quarter, 0},
                DhRow{0, 0, quarter, 0},      DhRow{0.5, 0, -quarter, 0}, DhRow{0, 0, quarter, 0},
                DhRow{0.08, 0, 0, 0}};
  model.dh7_T_tool = pose_from_xyz_rpy({0, 0, 0, -quarter, 0, 0});
  return model;
}

vpHomogeneousMatrix dh_base_T_tool(const DhModel &model, const JointVector &q)
{
  vpHomogeneousMatrix pose;
  for (int i = 0; i < kPa10Joints; ++i) {
    const DhRow &row = model.rows[i];
    vpHomogeneousMatrix rz, link, rx;
    rz.buildFrom(0, 0, 0, 0, 0, row.theta_offset + q[i]);
    link.buildFrom(row.a, 0, row.d, 0, 0, 0);
    rx.buildFrom(0, 0, 0, row.alpha, 0, 0);
    pose = pose * rz * link * rx;
  }
  return pose * model.dh7_T_tool;
}

}  // namespace vservo
