// SPDX-License-Identifier: GPL-2.0-or-later
// Every vservo command (as listed by `vservo --help`) has --help and rejects unknown
// options with one line and a non-zero exit.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"

namespace vservo {
namespace {

std::vector<std::string> listed_commands()
{
  const test::CommandResult help = test::run_vservo("--help");
  std::istringstream lines(help.output);
  std::vector<std::string> commands;
  bool in_list = false;
  for (std::string line; std::getline(lines, line);) {
    if (line == "commands:") {
      in_list = true;
      continue;
    }
    // A command's line starts with two spaces; its wrapped summary continues further in.
    if (in_list && line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ') {
      std::istringstream words(line);
      std::string name;
      words >> name;
      commands.push_back(name);
    }
  }
  return commands;
}

TEST(CliContract, TopLevelHelpListsTheCommands)
{
  const std::vector<std::string> commands = listed_commands();
  ASSERT_FALSE(commands.empty()) << "no command listed under 'commands:' in: " << test::run_vservo("--help").output;
  for (const char *expected : {"fk", "track", "sweep", "make-motion"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end()) << expected;
  EXPECT_NE(test::run_vservo("").exit_code, 0);
}

TEST(CliContract, EveryCommandHasHelpAndRejectsUnknownOptions)
{
  const std::vector<std::string> commands = listed_commands();
  // An empty list (help text that no longer parses) would check nothing.
  ASSERT_GE(commands.size(), 4u) << test::run_vservo("--help").output;
  for (const std::string &command : commands) {
    const test::CommandResult help = test::run_vservo(command + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.output.find("usage: vservo " + command), std::string::npos) << command << ": " << help.output;

    const test::CommandResult bad = test::run_vservo(command + " --no-such-option 1");
    EXPECT_EQ(bad.exit_code, 2) << command << ": " << bad.output;
    EXPECT_NE(bad.output.find("unknown option --no-such-option"), std::string::npos) << command << ": " << bad.output;
    EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << command << ": " << bad.output;
  }
}

// A frame `vservo synth` rendered into `folder` (empty when there is none).
std::filesystem::path rendered_frame(const std::filesystem::path &folder)
{
  for (const auto &entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".png")
      return entry.path();
  return {};
}

// Help is for an 80-column terminal when it is not a terminal at all (a pipe, as here): every
// line of every command's help, the top-level help's and the demos' fits, and the options a
// command cannot run without say so.
TEST(CliContract, EveryHelpFitsEightyColumnsAndNamesTheRequiredOptions)
{
  const std::vector<std::string> commands = listed_commands();
  ASSERT_GE(commands.size(), 4u);
  std::vector<std::pair<std::string, std::string>> helps{{"vservo --help", test::run_vservo("--help").output},
                                                         {"vservo-demo-color --help",
                                                          test::run_command(std::string(VSERVO_DEMO_BINARY) + " --help").output}};
  for (const std::string &command : commands)
    helps.emplace_back("vservo " + command + " --help", test::run_vservo(command + " --help").output);
  for (const auto &[what, text] : helps) {
    std::istringstream lines(text);
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      EXPECT_LE(line.size(), 80u) << what << " line " << number << ": " << line;
    }
    EXPECT_GT(number, 3) << what << ": " << text;
    EXPECT_EQ(text.find("(default: )"), std::string::npos) << what;
  }
  const std::string servo = test::run_vservo("servo --help").output;
  EXPECT_NE(servo.find("marker to servo on (its detector and its artwork)\n                            (required)"),
            std::string::npos)
      << servo;
  EXPECT_NE(servo.find("--out DIR"), std::string::npos);
  EXPECT_EQ(servo.find("[--out DIR]"), std::string::npos) << "a required option shown as optional";
}

// `--` ends the options: a file whose name starts with '-' is read as an input.
TEST(CliContract, DoubleDashEndsTheOptions)
{
  const test::ScratchDirectory scratch;
  const std::filesystem::path dir = scratch.path();
  const test::CommandResult synth = test::run_vservo("synth --marker color --spec " +
                                                     (test::source_dir() / "data/sequences/color_easy.yml").string() +
                                                     " --frames 1 --out " + (dir / "frames").string());
  ASSERT_EQ(synth.exit_code, 0) << synth.output;
  const std::filesystem::path frame = rendered_frame(dir / "frames");
  ASSERT_FALSE(frame.empty()) << "synth wrote no frame";
  std::filesystem::rename(frame, dir / "-odd-name.png");

  const std::string csv = (dir / "detections.csv").string();
  const test::CommandResult detect =
      test::run_command("cd " + dir.string() + " && " + VSERVO_VSERVO_BINARY + " detect --marker color --out " + csv +
                        " -- -odd-name.png");
  ASSERT_EQ(detect.exit_code, 0) << detect.output;
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row.rfind("-odd-name.png,1,", 0), 0u) << row;

  // A name that looks like an option needs the --.
  std::filesystem::copy_file(dir / "-odd-name.png", dir / "--odd-name.png");
  const std::string run = "cd " + dir.string() + " && " + VSERVO_VSERVO_BINARY + " detect --marker color --out " + csv;
  const test::CommandResult without = test::run_command(run + " --odd-name.png");
  EXPECT_NE(without.output.find("unknown option --odd-name.png"), std::string::npos) << without.output;
  const test::CommandResult with = test::run_command(run + " -- --odd-name.png");
  ASSERT_EQ(with.exit_code, 0) << with.output;
  std::ifstream again(csv);
  std::getline(again, header);
  std::getline(again, row);
  EXPECT_EQ(row.rfind("--odd-name.png,1,", 0), 0u) << row;
}

// A value outside the listed choices is refused when the command line is read, naming them.
TEST(CliContract, ChoicesAreCheckedAsTheyAreWritten)
{
  const test::ScratchDirectory scratch;
  const test::CommandResult four = test::run_vservo("track --motion x --points 4 --dt 1 --out " +
                                                    scratch.path().string());
  EXPECT_EQ(four.exit_code, 2) << four.output;
  EXPECT_NE(four.output.find("track: --points must be one of 1, 2, 3, got '4'"), std::string::npos) << four.output;
}

std::string file_text(const std::filesystem::path &path)
{
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Shipped data by name: `--motion fast` is <data dir>/motions/fast.txt, `--config color`
// <data dir>/config/color.yml, whichever folder the command runs in; an unknown name lists the
// shipped ones.
TEST(CliContract, ShippedDataIsNamedAndTheDataDirIsPrinted)
{
  const test::ScratchDirectory scratch;
  const std::filesystem::path dir = scratch.path();
  const test::CommandResult where = test::run_vservo("--data-dir");
  ASSERT_EQ(where.exit_code, 0) << where.output;
  const std::filesystem::path data_dir = where.output.substr(0, where.output.find('\n'));
  EXPECT_TRUE(std::filesystem::is_regular_file(data_dir / "motions" / "fast.txt")) << data_dir;
  EXPECT_TRUE(std::filesystem::is_regular_file(data_dir / "config" / "color.yml")) << data_dir;

  const std::string in_scratch = "cd " + dir.string() + " && " + VSERVO_VSERVO_BINARY + " ";
  const test::CommandResult by_name =
      test::run_command(in_scratch + "track --motion fast --points 1 --dt 1 --out " + (dir / "name").string());
  ASSERT_EQ(by_name.exit_code, 0) << by_name.output;
  const test::CommandResult by_path = test::run_vservo("track --motion " +
                                                       (test::source_dir() / "data/motions/fast.txt").string() +
                                                       " --points 1 --dt 1 --out " + (dir / "path").string());
  ASSERT_EQ(by_path.exit_code, 0) << by_path.output;
  EXPECT_EQ(file_text(dir / "name" / "steps.csv"), file_text(dir / "path" / "steps.csv"));

  const test::CommandResult unknown = test::run_command(in_scratch + "track --motion fastt --points 1 --dt 1 --out " +
                                                        (dir / "unknown").string());
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("--motion fastt: no such file, and not a name of vservo's shipped motions (fast, "),
            std::string::npos)
      << unknown.output;

  const std::string frames = (test::source_dir() / "data" / "config").string();  // any folder: no image is needed
  const test::CommandResult config = test::run_command(in_scratch + "detect --marker color --config colour --out " +
                                                       (dir / "d.csv").string() + " " + frames);
  EXPECT_NE(config.output.find("--config colour: no such file, and not a name of vservo's shipped config (apriltag, "
                               "color, "),
            std::string::npos)
      << config.output;
}

// A run that finds nothing says which default may be the reason: the texture detector's
// reference picture, when none was given.
TEST(CliContract, DetectWithoutAnyFoundFrameSaysWhy)
{
  const test::ScratchDirectory scratch;
  const std::filesystem::path dir = scratch.path();
  const test::CommandResult synth = test::run_vservo("synth --marker color --spec color_easy --frames 1 --out " +
                                                     (dir / "frames").string());
  ASSERT_EQ(synth.exit_code, 0) << synth.output;
  const std::string detect = "detect --marker texture --out " + (dir / "d.csv").string() + " " + (dir / "frames").string();
  const test::CommandResult plain = test::run_vservo(detect);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("detect: no frame showed the marker: the texture reference is the default picture"),
            std::string::npos)
      << plain.output;
  const std::filesystem::path frame = rendered_frame(dir / "frames");
  ASSERT_FALSE(frame.empty());
  const test::CommandResult with_reference = test::run_vservo(detect + " --reference " + frame.string());
  EXPECT_EQ(with_reference.exit_code, 0) << with_reference.output;
  EXPECT_EQ(with_reference.output.find("the texture reference is the default picture"), std::string::npos)
      << with_reference.output;
}

}  // namespace
}  // namespace vservo

