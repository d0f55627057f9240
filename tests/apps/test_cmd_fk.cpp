// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo fk`: the camera pose of the given joint angles.

#include <cstdio>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"

namespace vservo {
namespace {

using test::CommandResult;
using test::run_vservo;

TEST(VservoCommand, FkPrintsTheCameraPose)
{
  const CommandResult r = run_vservo("fk 0 -0.65 0 1.80 0 0.42 0");
  EXPECT_EQ(r.exit_code, 0);
  double x, y, z, roll, pitch, yaw;
  ASSERT_EQ(std::sscanf(r.output.c_str(), "%lf %lf %lf %lf %lf %lf", &x, &y, &z, &roll, &pitch, &yaw), 6)
      << r.output;
  EXPECT_NEAR(x, 0, 1e-6);
  EXPECT_NEAR(y, -0.319048, 1e-6);
  EXPECT_NEAR(z, 1.693589, 1e-6);
}

}  // namespace
}  // namespace vservo
