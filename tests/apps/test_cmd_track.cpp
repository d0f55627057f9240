// SPDX-License-Identifier: GPL-2.0-or-later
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

// --motion - reads the motion from standard input: the same steps as from the file; --out -
// is refused (a directory cannot go to standard output); the free camera under its new and old names.
TEST(VservoCommand, TrackReadsTheMotionFromStandardInputAndNamesTheFreeCamera)
{
  const test::ScratchDirectory scratch;
  const std::filesystem::path motion = test::source_dir() / "data" / "motions" / "fast.txt";
  const std::string common = "track --points 1 --dt 0.2 --robot free-camera ";
  const CommandResult named =
      run_vservo(common + "--motion " + motion.string() + " --out " + (scratch / "named").string());
  ASSERT_EQ(named.exit_code, 0) << named.output;
  const CommandResult piped = test::run_command("(" + std::string(VSERVO_VSERVO_BINARY) + " " + common +
                                                "--motion - --out " + (scratch / "piped").string() + " < " +
                                                motion.string() + ")");
  ASSERT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_EQ(test::read_file(scratch / "piped" / "steps.csv"), test::read_file(scratch / "named" / "steps.csv"));
  const CommandResult old_name = run_vservo("track --points 1 --dt 0.2 --robot camera --motion " + motion.string() +
                                            " --out " + (scratch / "old").string());
  ASSERT_EQ(old_name.exit_code, 0) << old_name.output;
  EXPECT_EQ(test::read_file(scratch / "old" / "steps.csv"), test::read_file(scratch / "named" / "steps.csv"));
  const CommandResult to_stdout = run_vservo(common + "--motion " + motion.string() + " --out -");
  EXPECT_NE(to_stdout.exit_code, 0);
  EXPECT_NE(to_stdout.output.find("--out -: vservo track writes a directory of files"), std::string::npos)
      << to_stdout.output;
  // The help wrapped, read as one line.
  std::string help = run_vservo("track --help").output;
  for (std::size_t at; (at = help.find("\n ")) != std::string::npos || (at = help.find("  ")) != std::string::npos;)
    help.replace(at, 2, " ");
  EXPECT_NE(help.find("camera: the older name of free-camera, still accepted"), std::string::npos) << help;
  EXPECT_NE(help.find("--camera-params: its older name, still accepted"), std::string::npos) << help;
}

}  // namespace
}  // namespace vservo
