// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The PA10 as a standard Denavit-Hartenberg table, equivalent to the chain of Pa10Model.

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/robot/Pa10Model.h>

namespace vservo {

/// One link in standard DH: A_i = Rz(theta_offset + q_i) Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  double d;             ///< m
  double a;             ///< m
  double alpha;         ///< rad
  double theta_offset;  ///< rad
};

struct DhModel {
  std::array<DhRow, kPa10Joints> rows;
  /// Constant transform from DH frame 7 to the chain's tool frame (the two joint-7
  /// frames differ by a turn about the common z axis).
  vpHomogeneousMatrix dh7_T_tool;
};

/// d = (0.316, 0, 0.45, 0, 0.5, 0, 0.08) m, a = 0, alpha = (-90, 90, -90, 90, -90, 90, 0) deg,
/// no theta offsets; the base frame is Pa10Model's base frame.
DhModel make_pa10_dh_model();

/// base_T_tool from the DH table.
vpHomogeneousMatrix dh_base_T_tool(const DhModel &model, const JointVector &q);

}  // namespace vservo
