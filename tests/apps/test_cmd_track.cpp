// `vservo track`: the contracted CSV files and plots, and bad arguments (of track, fk and the
// command itself) in one line with a non-zero exit.

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"

namespace vservo {
namespace {

using test::CommandResult;
using test::first_line;
using test::run_vservo;

TEST(VservoCommand, BadArgumentsGiveOneLineAndANonZeroExit)
{
  const test::ScratchDirectory scratch;
  const std::pair<std::string, std::string> cases[] = {
      {"fk 0 0 0", "expected at least 7 Q argument(s), got 3"},
      {"fk 0 0 0 0 0 0 x", "joint angle Q7: expected a decimal number, got 'x'"},
      {"track --motion M --points 1 --dt 0 --out /tmp/x", "--dt must be in 0.001..10 s"},
      {"track --motion M --points 1 --dt nan --out /tmp/x", "--dt S (time step per pose, seconds): expected a decimal number, got 'nan'"},
      {"track --motion M --points 4 --dt 1 --out /tmp/x", "--points must be one of 1, 2, 3, got '4'"},
      {"track --motion M --points 1 --dt 1", "missing --out DIR"},
      {"track --motion M --points 1 --dt 1 --out /tmp/x --limit soft", "--limit must be one of scale, clamp"},
      {"track --bogus 1", "unknown option --bogus"},
      {"track --motion /nonexistent.txt --points 1 --dt 1 --out " + (scratch / "badmotion").string(),
       "motion file /nonexistent.txt: no such file"},
      {"nonsense", "unknown command 'nonsense'"},
  };
  for (const auto &[arguments, expected] : cases) {
    const CommandResult r = run_vservo(arguments);
    EXPECT_NE(r.exit_code, 0) << arguments;
    EXPECT_NE(r.output.find(expected), std::string::npos) << arguments << " printed: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << arguments << " printed: " << r.output;
  }
}

TEST(VservoCommand, TrackWritesTheContractedCsvFilesAndPlots)
{
  const test::ScratchDirectory scratch;
  const auto dir = scratch / "track";  // not there yet: track makes it
  const std::filesystem::path motion = test::source_dir() / "data" / "motions" / "fast.txt";
  const CommandResult r = run_vservo("track --motion " + motion.string() + " --points 3 --dt 0.1 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(first_line(dir / "steps.csv"),
            "step,t,q1,q2,q3,q4,q5,q6,q7,tool_x,tool_y,tool_z,tool_roll,tool_pitch,tool_yaw,cam_x,cam_y,cam_z,"
            "cam_roll,cam_pitch,cam_yaw,err_max_px,err_after_max_px,vel_ratio_max,saturated,vx,vy,vz,wx,wy,wz");
  EXPECT_EQ(first_line(dir / "summary.csv"),
            "motion,points,dt,max_err_px,rms_err_px,max_err_after_px,saturated_steps,tracked,robot");
  for (const char *plot : {"joints.png", "tool_pose.png", "error.png"})
    EXPECT_GT(std::filesystem::file_size(dir / plot), 1000u) << plot;
  for (const auto &entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << "left behind: " << entry.path();
}

}  // namespace
}  // namespace vservo
