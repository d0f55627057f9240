// SPDX-License-Identifier: GPL-2.0-or-later
// The steps.csv of both commands: the closed loop's columns with the renderer's unpainted pixel
// count, the tracking experiment's, and the executed camera twist at the end of both.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/TrackingLog.h>

namespace vservo {
namespace {

std::vector<std::string> cells(const std::string &line)
{
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
    out.push_back(cell);
  return out;
}

TEST(ClosedLoopLog, StepsHoldTheUnpaintedPixelCountThenTheCameraTwist)
{
  LoopStep painted, unpainted;
  unpainted.step = 1;
  unpainted.unpainted_px = 1234;
  unpainted.camera_twist = {0.5, -0.25, 0.125, 1.5, -2, 3};
  std::ostringstream out;
  write_servo_steps(out, {painted, unpainted});
  std::istringstream in(out.str());
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "step,t,found,detect_ms,err_max_px,det_err_max_px,q1,q2,q3,q4,q5,q6,q7,"
                    "qd1,qd2,qd3,qd4,qd5,qd6,qd7,tau_ms,unpainted_px,vx,vy,vz,wx,wy,wz");
  const std::size_t columns = cells(header).size();
  const std::vector<std::string> a = cells(first), b = cells(second);
  ASSERT_EQ(a.size(), columns);
  ASSERT_EQ(b.size(), columns);
  EXPECT_EQ(a[columns - 7], "0");
  EXPECT_EQ(b[columns - 7], "1234");
  const std::vector<std::string> twist(b.end() - 6, b.end());
  EXPECT_EQ(twist, (std::vector<std::string>{"0.5", "-0.25", "0.125", "1.5", "-2", "3"}));
}

TEST(TrackingLog, StepsLogTheConfigurationAfterTheMoveThenTheCameraTwist)
{
  LoopStep step;
  step.q_at_image.fill(1.0);
  step.q_after_move.fill(2.0);
  step.requested_velocity_ratio = 0.75;
  step.camera_twist = {0.5, -0.25, 0.125, 1.5, -2, 3};
  std::ostringstream out;
  write_tracking_steps(out, {step});
  std::istringstream in(out.str());
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "step,t,q1,q2,q3,q4,q5,q6,q7,tool_x,tool_y,tool_z,tool_roll,tool_pitch,tool_yaw,cam_x,cam_y,cam_z,"
                    "cam_roll,cam_pitch,cam_yaw,err_max_px,err_after_max_px,vel_ratio_max,saturated,"
                    "vx,vy,vz,wx,wy,wz");
  const std::vector<std::string> c = cells(row);
  ASSERT_EQ(c.size(), cells(header).size());
  for (int i = 2; i < 9; ++i)
    EXPECT_EQ(c[i], "2") << "q" << i - 1 << " is the configuration after the move";
  EXPECT_EQ(c[23], "0.75") << "vel_ratio_max is the requested step's";
  const std::vector<std::string> twist(c.end() - 6, c.end());
  EXPECT_EQ(twist, (std::vector<std::string>{"0.5", "-0.25", "0.125", "1.5", "-2", "3"}));
}

}  // namespace
}  // namespace vservo
