// The closed loop's steps.csv: its columns, and the renderer's unpainted pixel count last.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/loop/ClosedLoopLog.h>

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

TEST(ClosedLoopLog, StepsEndWithTheUnpaintedPixelCount)
{
  ClosedLoopStep painted, unpainted;
  unpainted.step = 1;
  unpainted.unpainted_px = 1234;
  std::ostringstream out;
  write_servo_steps(out, {painted, unpainted});
  std::istringstream in(out.str());
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "step,t,found,detect_ms,err_max_px,det_err_max_px,q1,q2,q3,q4,q5,q6,q7,"
                    "qd1,qd2,qd3,qd4,qd5,qd6,qd7,tau_ms,unpainted_px");
  const std::size_t columns = cells(header).size();
  ASSERT_EQ(cells(first).size(), columns);
  ASSERT_EQ(cells(second).size(), columns);
  EXPECT_EQ(cells(first).back(), "0");
  EXPECT_EQ(cells(second).back(), "1234");
}

}  // namespace
}  // namespace vservo
