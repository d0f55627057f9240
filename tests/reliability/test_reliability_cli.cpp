// SPDX-License-Identifier: GPL-2.0-or-later
// Table-driven: every command `vservo --help` lists (and the demo and benchmark programs), run
// with bad values for each of its numeric options: not a number, trailing junk, hexadecimal,
// overflow, underflow, NaN, empty, below and above its valid range, and a missing value. Each
// must exit with status 2 and print one line that names the option (a range error names no
// other option). The table is checked against the commands' --help, so that a new numeric
// option cannot be left out.

#include <atomic>
#include <cctype>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"

namespace vservo {
namespace {

namespace fs = std::filesystem;

struct NumericOption {
  std::string name;   ///< "dt", or "Q3" for a positional joint angle of fk
  std::string below;  ///< a number just below the valid range
  std::string above;  ///< and one above it
};

struct CommandCase {
  std::string program;  ///< "vservo track", "vservo-demo-color", "vservo_bench"
  /// The other arguments, valid: (option, value) pairs, then positionals.
  std::vector<std::pair<std::string, std::string>> required;
  std::vector<std::string> positionals;
  std::vector<NumericOption> options;
};

std::string source(const std::string &path) { return std::string(VSERVO_SOURCE_DIR) + "/" + path; }

std::vector<CommandCase> command_cases(const fs::path &tmp)
{
  const std::string motion = source("data/motions/fast.txt");
  const std::vector<NumericOption> tracking{
      {"z", "0.001", "101"}, {"damping", "-1", "2e6"}, {"lost-px", "0.5", "2e6"}};
  std::vector<NumericOption> track{{"dt", "0.0001", "11"}, {"points", "0", "4"}};
  track.insert(track.end(), tracking.begin(), tracking.end());
  std::vector<NumericOption> sweep{
      {"dt-from", "0.0001", "11"}, {"dt-step", "1e-9", "11"}, {"dt-min", "0.0001", "11"}, {"points", "0", "4"}};
  sweep.insert(sweep.end(), tracking.begin(), tracking.end());
  const std::vector<NumericOption> servo{
      {"dt", "0.0001", "11"},     {"tau", "-0.001", "11"},  {"points", "0", "5"},
      {"servo-gain", "0", "1.5"}, {"iterations", "0", "21"}, {"joint-limit-zone", "-0.1", "0.5"},
      {"joint-limit-gain", "-1", "101"}, {"z", "0.001", "101"}, {"damping", "-1", "2e6"},
      {"light-gain", "-1", "101"}, {"blur", "-1", "101"},   {"noise", "-1", "256"}};
  std::vector<NumericOption> fk;
  for (int q = 1; q <= 7; ++q)
    fk.push_back({"Q" + std::to_string(q), "-6.3", "6.3"});
  const std::vector<std::pair<std::string, std::string>> servo_required{
      {"marker", "color"}, {"motion", motion}, {"dt", "0.05"}, {"tau", "0.003"}, {"out", (tmp / "servo").string()}};
  return {
      {"vservo fk", {}, {"0", "-0.65", "0", "1.8", "0", "0.42", "0"}, fk},
      {"vservo make-motion", {{"out", (tmp / "motions").string()}}, {}, {{"seed", "-1", "3e9"}, {"poses", "1", "100001"}}},
      {"vservo texture", {}, {}, {}},      // no numeric option
      {"vservo track", {{"motion", motion}, {"points", "1"}, {"dt", "0.1"}, {"out", (tmp / "track").string()}}, {}, track},
      {"vservo sweep", {{"motion", motion}, {"out", (tmp / "sweep").string()}}, {}, sweep},
      {"vservo detect",
       {{"marker", "apriltag"}, {"out", (tmp / "d.csv").string()}},
       {(tmp / "frame.png").string()},
       {{"tag-id", "-1", "100001"}, {"tag-size", "0", "11"}, {"decimation", "0.5", "9"}, {"threads", "0", "65"}}},
      {"vservo eval",
       {{"detections", (tmp / "d.csv").string()}, {"gt", (tmp / "gt.csv").string()}, {"out", (tmp / "eval").string()}},
       {},
       {{"tolerance", "0", "1001"}}},
      {"vservo synth",
       {{"marker", "color"}, {"spec", source("data/sequences/color_easy.yml")}, {"out", (tmp / "synth").string()}},
       {},
       {{"frames", "0", "10001"}}},
      {"vservo sensitivity",
       {{"marker", "color"}, {"factors", "gain"}, {"out", (tmp / "sensitivity").string()}},
       {},
       {{"samples", "0", "1001"}, {"seed", "-1", "3e9"}, {"tolerance", "0", "1001"}, {"values", "-1", "101"}}},
      {"vservo servo", servo_required, {}, servo},
      {"vservo-demo-color", {{"out", (tmp / "demo").string()}}, {}, {{"dt", "0.0001", "11"}, {"light-gain", "-1", "101"}}},
      {"vservo_bench", {{"real", tmp.string()}}, {}, {{"repeats", "0", "1001"}, {"loop-every", "0", "100001"}}},
  };
}

std::string binary_of(const std::string &program)
{
  if (program == "vservo-demo-color")
    return VSERVO_DEMO_BINARY;
  if (program == "vservo_bench")
    return VSERVO_BENCH_BINARY;
  return std::string(VSERVO_VSERVO_BINARY) + " " + program.substr(program.find(' ') + 1);
}

std::string shell_quoted(const std::string &text)
{
  std::string quoted = "'";
  for (const char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// One bad command line: the program, its arguments, the option it is about.
struct BadRun {
  std::string program;
  std::string option;
  std::string value;  ///< what was given ("(missing)" for a missing value)
  bool range = false;  ///< a value out of range: the message names this option only
  std::string command_line;
};

/// The command line with `option` set to `value` (or given without a value when `value` is
/// empty and `missing`), every other argument valid.
std::string command_line(const CommandCase &c, const NumericOption &option, const std::string &value, bool missing,
                         bool followed_by_option)
{
  std::string line = binary_of(c.program);
  const bool positional = option.name[0] == 'Q';
  for (const auto &[name, text] : c.required)
    if (name != option.name)
      line += " --" + name + " " + shell_quoted(text);
  for (std::size_t k = 0; k < c.positionals.size(); ++k)
    line += " " + shell_quoted(positional && k + 1 == std::stoul(option.name.substr(1)) ? value : c.positionals[k]);
  if (positional)
    return line;
  if (missing)
    return followed_by_option ? binary_of(c.program) + " --" + option.name + line.substr(binary_of(c.program).size())
                              : line + " --" + option.name;
  return line + " --" + option.name + " " + shell_quoted(value);
}

std::vector<BadRun> bad_runs(const std::vector<CommandCase> &cases)
{
  // Every class of bad value, both sides of the range and a missing value on the first option of
  // each command; on the others a value beyond the range and a missing value (all of them go
  // through the shared parser, which tests/reliability/test_reliability_numbers.cpp checks class
  // by class): every run is a process start, loading ViSP and OpenCV.
  const std::vector<std::string> every_class{"abc", "1.5x", "0x10", "1e999", "1e-400", "nan", "inf", ""};
  std::vector<BadRun> runs;
  for (const CommandCase &c : cases) {
    if (c.program == "vservo_bench" && !fs::exists(VSERVO_BENCH_BINARY))
      continue;
    for (std::size_t k = 0; k < c.options.size(); ++k) {
      const NumericOption &o = c.options[k];
      const bool positional = o.name[0] == 'Q';
      if (k == 0) {
        for (const std::string &v : every_class)
          runs.push_back({c.program, o.name, v, false, command_line(c, o, v, false, false)});
        runs.push_back({c.program, o.name, o.below, true, command_line(c, o, o.below, false, false)});
      }
      runs.push_back({c.program, o.name, o.above, true, command_line(c, o, o.above, false, false)});
      if (!positional) {
        runs.push_back({c.program, o.name, "(missing, before an option)", false, command_line(c, o, "", true, true)});
        if (k == 0)
          runs.push_back({c.program, o.name, "(missing, last)", false, command_line(c, o, "", true, false)});
      }
    }
  }
  return runs;
}

/// The "--name" words of a message.
std::vector<std::string> option_names(const std::string &text)
{
  std::vector<std::string> names;
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at + 2)) {
    std::size_t end = at + 2;
    while (end < text.size() && (std::islower(static_cast<unsigned char>(text[end])) || text[end] == '-'))
      ++end;
    if (end > at + 2)
      names.push_back(text.substr(at, end - at));
    at = end - 2;
  }
  return names;
}

/// What is wrong with the run's result, or "".
std::string problem_of(const BadRun &run, const test::CommandResult &result)
{
  const std::string named = run.option[0] == 'Q' ? run.option : "--" + run.option;
  if (result.exit_code != 2)
    return "exit status " + std::to_string(result.exit_code) + ", expected 2";
  if (std::count(result.output.begin(), result.output.end(), '\n') != 1)
    return "not one line";
  if (result.output.find(named) == std::string::npos)
    return "the message does not name " + named;
  if (run.range)
    for (const std::string &other : option_names(result.output))
      if (other != named)
        return "a range error that also names " + other;
  return "";
}

/// The options of `program` whose value is a number, read from its --help.
std::set<std::string> numeric_options_in_help(const std::string &program)
{
  static const std::set<std::string> numeric_values{"S",  "S|auto", "auto|S", "METRES",   "PX", "PX_PER_RAD",
                                                    "RAD2_PER_S", "G", "SIGMA_PX", "SIGMA", "N",  "M",
                                                    "F",  "1|3",    "1|2|3"};
  const test::CommandResult help = test::run_command(binary_of(program) + " --help");
  std::set<std::string> options;
  std::istringstream lines(help.output);
  for (std::string line; std::getline(lines, line);) {
    // "  --name VALUE   help"
    if (line.compare(0, 4, "  --") != 0)
      continue;
    std::istringstream words(line.substr(4));
    std::string name, value;
    words >> name >> value;
    if (numeric_values.count(value))
      options.insert(name);
  }
  return options;
}

TEST(ReliabilityCli, TheTableCoversEveryNumericOptionOfEveryCommand)
{
  const test::ScratchDirectory tmp("cli-table");
  const test::CommandResult help = test::run_vservo("--help");
  std::set<std::string> listed;
  for (const CommandCase &c : command_cases(tmp.path()))
    listed.insert(c.program);
  std::istringstream lines(help.output.substr(help.output.find("commands:")));
  std::string heading;
  std::getline(lines, heading);  // "commands:"
  for (std::string line; std::getline(lines, line);) {
    if (line.size() <= 2 || line[2] == ' ')
      continue;
    const std::string name = line.substr(2, line.find(' ', 2) - 2);
    EXPECT_TRUE(listed.count("vservo " + name)) << "vservo " << name << " is not in the table";
  }
  for (const CommandCase &c : command_cases(tmp.path())) {
    if (c.program == "vservo_bench" && !fs::exists(VSERVO_BENCH_BINARY))
      continue;
    std::set<std::string> in_table;
    for (const NumericOption &o : c.options)
      in_table.insert(o.name);
    for (const std::string &option : numeric_options_in_help(c.program))
      EXPECT_TRUE(in_table.count(option)) << c.program << " --" << option << " is not in the table";
  }
}

TEST(ReliabilityCli, EveryNumericOptionRefusesBadValuesWithExitTwoAndOneLineNamingIt)
{
  const test::ScratchDirectory tmp("cli-values");
  cv::imwrite((tmp / "frame.png").string(), cv::Mat(20, 20, CV_8UC3, cv::Scalar(9, 9, 9)));
  const std::vector<CommandCase> cases = command_cases(tmp.path());
  const std::vector<BadRun> runs = bad_runs(cases);
  // A few at a time: each run is a process start, mostly the dynamic loader's work.
  std::vector<test::CommandResult> results(runs.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 3; ++w)
    workers.emplace_back([&] {
      for (std::size_t k; (k = next++) < runs.size();)
        results[k] = test::run_command(runs[k].command_line);
    });
  for (std::thread &w : workers)
    w.join();

  std::map<std::string, std::pair<std::size_t, std::size_t>> per_program;  // tried, failures
  std::map<std::string, std::set<std::string>> options_of;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string problem = problem_of(runs[k], results[k]);
    auto &[tried, failures] = per_program[runs[k].program];
    ++tried;
    failures += problem.empty() ? 0 : 1;
    options_of[runs[k].program].insert(runs[k].option);
    EXPECT_EQ(problem, "") << runs[k].program << " --" << runs[k].option << " '" << runs[k].value
                           << "': " << results[k].output;
  }
  for (const CommandCase &c : cases)
    if (per_program.count(c.program))
      std::cout << "checked " << per_program[c.program].first << " bad values for the "
                << options_of[c.program].size() << " numeric option(s) of " << c.program
                << ": exit status 2, one line naming the option, " << per_program[c.program].second << " failures\n";
}

}  // namespace
}  // namespace vservo
