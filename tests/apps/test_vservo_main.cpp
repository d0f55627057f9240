// Every vservo command (as listed by `vservo --help`) has --help and rejects unknown
// options with one line and a non-zero exit.

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"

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
    if (in_list && line.size() > 2 && line.compare(0, 2, "  ") == 0) {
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

}  // namespace
}  // namespace vservo
