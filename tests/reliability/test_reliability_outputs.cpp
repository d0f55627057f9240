// SPDX-License-Identifier: GPL-2.0-or-later
// No command replaces a file it did not write, and a run killed at any moment (SIGKILL) leaves
// its output directory holding the previous complete set of results or the new complete set,
// never a mix; a rerun into the same directory leaves no stale file of the earlier run.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <map>
#include <memory>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/io/OutputFiles.h>

extern char **environ;

namespace vservo {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path &path) { return "'" + path.string() + "'"; }

const std::string kMotion = std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt";
const std::string kSpec = std::string(VSERVO_SOURCE_DIR) + "/data/sequences/color_easy.yml";

/// A command of vservo, an output it must not replace, and how that output is named to it.
struct ForeignCase {
  std::string what;
  std::string expected;  ///< in the one-line message
  std::function<fs::path(const fs::path &dir)> foreign;    ///< creates the user's file, returns it
  std::function<std::string(const fs::path &dir)> command;  ///< the arguments
};

fs::path user_file(const fs::path &path, const std::string &text = "the user's own file\n")
{
  return test::write_file(path, text);
}

fs::path user_image(const fs::path &path)
{
  fs::create_directories(path.parent_path());
  cv::imwrite(path.string(), cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
  return path;
}

std::vector<ForeignCase> foreign_cases()
{
  const std::string track = "track --motion " + kMotion + " --points 1 --dt 0.1 --out ";
  const std::string servo = "servo --marker color --motion " + kMotion + " --dt 0.05 --tau 0.003 ";
  return {
      {"track: a file of the user in --out", "notes.txt", [](const fs::path &d) { return user_file(d / "out" / "notes.txt"); },
       [=](const fs::path &d) { return track + q(d / "out"); }},
      {"track: --out is a file", "exists and is not a directory", [](const fs::path &d) { return user_file(d / "out"); },
       [=](const fs::path &d) { return track + q(d / "out"); }},
      {"track: a foreign joints.png", "joints.png", [](const fs::path &d) { return user_image(d / "out" / "joints.png"); },
       [=](const fs::path &d) { return track + q(d / "out"); }},
      {"sweep: a foreign sweep.csv", "sweep.csv", [](const fs::path &d) { return user_file(d / "out" / "sweep.csv", "a,b\n1,2\n"); },
       [](const fs::path &d) { return "sweep --motion " + kMotion + " --points 1 --out " + q(d / "out"); }},
      {"make-motion: a slow.txt that is no motion", "slow.txt", [](const fs::path &d) { return user_file(d / "out" / "slow.txt"); },
       [](const fs::path &d) { return "make-motion --out " + q(d / "out"); }},
      {"detect: --out names an image (a forgotten CSV name)", "marker_color_01.png exists and is not an output of vservo detect",
       [](const fs::path &d) { return user_image(d / "frames" / "marker_color_01.png"); },
       [](const fs::path &d) {
         return "detect --marker color --out " + q(d / "frames" / "marker_color_01.png") + " " + q(d / "frames");
       }},
      {"detect: a user image in --annotate", "a.png", [](const fs::path &d) {
         user_image(d / "in" / "a.png");
         return user_image(d / "ann" / "a.png");
       },
       [](const fs::path &d) {
         return "detect --marker color --annotate " + q(d / "ann") + " --out " + q(d / "d.csv") + " " + q(d / "in");
       }},
      {"detect: --annotate is the input directory", "holds the input", [](const fs::path &d) { return user_image(d / "in" / "a.png"); },
       [](const fs::path &d) {
         return "detect --marker color --annotate " + q(d / "in") + " --out " + q(d / "d.csv") + " " + q(d / "in");
       }},
      {"eval: a foreign summary.txt", "summary.txt", [](const fs::path &d) { return user_file(d / "out" / "summary.txt"); },
       [](const fs::path &d) {
         return "eval --detections " + q(d / "d.csv") + " --gt " + q(d / "gt.csv") + " --out " + q(d / "out");
       }},
      {"texture: --out is the user's image", "photo.png exists and is not an output", [](const fs::path &d) { return user_image(d / "photo.png"); },
       [](const fs::path &d) { return "texture --marker color --out " + q(d / "photo.png"); }},
      {"synth: a user image in --out", "holiday.png", [](const fs::path &d) { return user_image(d / "out" / "holiday.png"); },
       [](const fs::path &d) { return "synth --marker color --spec " + kSpec + " --frames 1 --out " + q(d / "out"); }},
      {"sensitivity: a foreign file in --out", "sensitivity.csv", [](const fs::path &d) { return user_file(d / "out" / "sensitivity.csv"); },
       [](const fs::path &d) {
         return "sensitivity --marker color --factors gain --samples 1 --out " + q(d / "out");
       }},
      {"servo: --video names the user's file", "holiday.avi exists and is not an output", [](const fs::path &d) { return user_file(d / "holiday.avi"); },
       [=](const fs::path &d) { return servo + "--video " + q(d / "holiday.avi") + " --out " + q(d / "out"); }},
      {"servo: a foreign steps.csv in --out", "steps.csv", [](const fs::path &d) { return user_file(d / "out" / "steps.csv"); },
       [=](const fs::path &d) { return servo + "--out " + q(d / "out"); }},
  };
}

TEST(ReliabilityOutputs, NoCommandReplacesAFileItDidNotWrite)
{
  std::size_t tried = 0, failures = 0;
  std::map<std::string, int> per_command;  // in the order of the first word of `what`
  for (const ForeignCase &c : foreign_cases()) {
    ++per_command[c.what.substr(0, c.what.find(':'))];
    const test::ScratchDirectory dir("foreign");
    const fs::path foreign = c.foreign(dir.path());
    const std::string before = test::read_file(foreign);
    const auto contents_before = test::directory_contents(dir.path());
    const test::CommandResult run = test::run_vservo(c.command(dir.path()));
    ++tried;
    const bool ok = run.exit_code != 0 && test::read_file(foreign) == before &&
                    test::directory_contents(dir.path()) == contents_before &&
                    std::count(run.output.begin(), run.output.end(), '\n') == 1 &&
                    run.output.find(c.expected) != std::string::npos;
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << c.what << ": exit " << run.exit_code << ", " << run.output;
  }
  if (fs::exists(VSERVO_BENCH_BINARY)) {
    const test::ScratchDirectory dir("foreign-bench");
    const fs::path foreign = user_file(dir / "csv" / "detection.csv");
    fs::create_directories(dir / "real");
    const test::CommandResult run = test::run_command(std::string(VSERVO_BENCH_BINARY) + " --real " + q(dir / "real") +
                                                      " --csv " + q(dir / "csv"));
    ++tried;
    ++per_command["vservo_bench"];
    const bool ok = run.exit_code != 0 && test::read_file(foreign) == "the user's own file\n";
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << "vservo_bench --csv: " << run.output;
  }
  std::string counts;
  for (const auto &[command, count] : per_command)
    counts += (counts.empty() ? "" : ", ") + command + " " + std::to_string(count);
  std::cout << "checked " << tried << " runs of the writing commands against a file they did not write (" << counts
            << "): refused in one line, nothing changed, " << failures << " failures\n";
}

TEST(ReliabilityOutputs, ANonFiniteResultIsAnErrorAndNothingIsWritten)
{
  const test::ScratchDirectory dir("non-finite");
  for (const double value : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    AtomicTextFile file(dir / "results.csv");
    file.stream() << "a,b\n1," << value << '\n';
    try {
      file.commit();
      ADD_FAILURE() << value << " was written";
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find((dir / "results.csv").string() + ": a computed value is not finite"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(test::directory_contents(dir.path()).empty()) << "a results file or a temporary was left";
}

TEST(ReliabilityOutputs, AnOutputDirectoryTakesOnlyItsDeclaredFiles)
{
  const test::ScratchDirectory dir("declared");
  OutputDirectory out(dir / "run", "vservo test", {csv_kind("steps.csv", "step,t")});
  EXPECT_THROW(out.file("other.csv"), std::logic_error);
  EXPECT_TRUE(out.holds(dir / "run" / "loop.avi"));
  EXPECT_FALSE(out.holds(dir / "loop.avi"));
  test::write_file(out.file("steps.csv"), "step,t\n0,0\n");
  out.commit();
  EXPECT_EQ(test::read_file(dir / "run" / "steps.csv"), "step,t\n0,0\n");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir / "run");
  EXPECT_THROW(OutputDirectory(".", "vservo test", {csv_kind("steps.csv", "step,t")}), std::runtime_error);
  EXPECT_THROW(OutputDirectory("..", "vservo test", {csv_kind("steps.csv", "step,t")}), std::runtime_error);
  fs::current_path(cwd);
}

TEST(ReliabilityOutputs, RerunReplacesItsOwnOutputAndLeavesNoStaleFile)
{
  const test::ScratchDirectory dir("rerun");
  const std::string synth = "synth --marker color --spec " + kSpec + " --out " + q(dir / "frames") + " --frames ";
  ASSERT_EQ(test::run_vservo(synth + "3").exit_code, 0);
  ASSERT_EQ(test::directory_contents(dir / "frames").size(), 5u);  // 3 frames, ground truth, conditions
  const test::CommandResult again = test::run_vservo(synth + "2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto contents = test::directory_contents(dir / "frames");
  EXPECT_EQ(contents.size(), 4u);
  EXPECT_EQ(contents.count("color_easy_003.png"), 0u) << "a stale frame of the first run";
  for (const std::string &args : {"make-motion --out " + q(dir / "motions"), "texture --marker color --out " +
                                                                                  q(dir / "art.png")}) {
    ASSERT_EQ(test::run_vservo(args).exit_code, 0) << args;
    const test::CommandResult twice = test::run_vservo(args);
    EXPECT_EQ(twice.exit_code, 0) << args << ": " << twice.output;
  }
  // Nothing but the outputs: no staging directory or temporary is left beside them.
  for (const auto &entry : fs::directory_iterator(dir.path()))
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
}

/// Runs vservo with `args` in a child process and kills it with SIGKILL once `ready` holds
/// (polled every 5 ms) or after `timeout`; true when it was killed before it ended. The timeout
/// only keeps a hung child from outliving the test (ctest's TIMEOUT bounds the test): it is not
/// a speed limit, a servo run with its plots took over 120 s on a starved machine.
bool run_and_kill(const std::vector<std::string> &args, const std::function<bool()> &ready,
                  std::chrono::seconds timeout = std::chrono::seconds(540))
{
  std::vector<std::string> argv_text = test::vservo_argv(args);
  const std::vector<char *> argv = test::c_strings(argv_text);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return false;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (std::chrono::steady_clock::now() - start < timeout) {
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return false;  // ended by itself
    if (ready()) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return WIFSIGNALED(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return true;
}

/// The staging directory of a run into `dir` (".NAME.staging-PID" beside it), if any.
fs::path staging_of(const fs::path &dir)
{
  for (const auto &entry : fs::directory_iterator(dir.parent_path()))
    if (entry.path().filename().string().rfind("." + dir.filename().string() + ".staging-", 0) == 0)
      return entry.path();
  return {};
}

/// The temporary under which the video `avi` is written by a running vservo (".loop.partial-PID.avi").
fs::path temporary_video(const fs::path &avi)
{
  for (const auto &entry : fs::directory_iterator(avi.parent_path()))
    if (entry.path().filename().string().rfind("." + avi.stem().string() + ".partial-", 0) == 0)
      return entry.path();
  return {};
}

std::size_t files_in(const fs::path &dir)
{
  std::error_code error;
  std::size_t count = 0;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error))
    ++count;
  return count;
}

TEST(ReliabilityOutputs, KilledRunsLeaveThePreviousOrTheNewCompleteSet)
{
  const test::ScratchDirectory dir("sigkill");
  const fs::path out = dir / "frames";
  const std::vector<std::string> first{"synth", "--marker", "color", "--spec", kSpec, "--frames", "2", "--out",
                                       out.string()};
  std::vector<std::string> second = first;
  second[6] = "4";
  ASSERT_EQ(test::run_vservo("synth --marker color --spec " + kSpec + " --frames 2 --out " + q(out)).exit_code, 0);
  const auto previous = test::directory_contents(out);
  std::vector<std::string> reference_args = second;
  reference_args.back() = (dir / "reference").string();
  ASSERT_FALSE(run_and_kill(reference_args, [] { return false; }));
  const auto complete = test::directory_contents(dir / "reference");
  ASSERT_EQ(complete.size(), 6u);

  // Killed while the staging directory is still empty, while it holds some frames, and at
  // growing delays that reach the end of the run.
  std::size_t killed = 0, runs = 0, failures = 0;
  const std::vector<std::function<bool()>> moments{
      [&] { return !staging_of(out).empty(); },
      [&] { return files_in(staging_of(out)) >= 2; },
      [&] { return files_in(staging_of(out)) >= 4; },
  };
  std::vector<std::function<bool()>> all = moments;
  for (int ms = 100; ms <= 6400; ms *= 4) {
    const auto start = std::make_shared<std::chrono::steady_clock::time_point>();
    all.push_back([start, ms, first_call = std::make_shared<bool>(true)]() mutable {
      if (*first_call) {
        *start = std::chrono::steady_clock::now();
        *first_call = false;
      }
      return std::chrono::steady_clock::now() - *start > std::chrono::milliseconds(ms);
    });
  }
  auto before = previous;
  for (const auto &moment : all) {
    ++runs;
    killed += run_and_kill(second, moment) ? 1 : 0;
    const auto now = test::directory_contents(out);
    const bool ok = now == before || now == complete;
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << "a mix after a kill: " << now.size() << " files";
    before = now;
  }
  EXPECT_GE(killed, 4u);
  // The staging directory a killed run leaves is removed by the next run.
  ASSERT_FALSE(run_and_kill(first, [] { return false; }));
  EXPECT_EQ(test::directory_contents(out), previous);
  EXPECT_TRUE(staging_of(out).empty());
  std::cout << "checked " << runs << " runs of vservo synth into a directory holding an earlier run, " << killed
            << " of them killed (SIGKILL) at increasing moments: the directory held the previous or the new complete "
               "set, "
            << failures << " failures\n";
}

/// True when `bytes` is a finished AVI: its RIFF chunk size, written when the file is closed,
/// matches the file's size.
bool complete_avi(const std::string &bytes)
{
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0)
    return false;
  std::uint32_t riff_size = 0;
  for (int k = 3; k >= 0; --k)
    riff_size = (riff_size << 8) | static_cast<unsigned char>(bytes[4 + k]);
  return riff_size + 8 == bytes.size();
}

/// File names, and for CSVs the number of lines: what a complete servo run holds (its times
/// differ from run to run, so not its bytes).
std::map<std::string, std::size_t> shape_of(const std::map<std::string, std::string> &contents)
{
  std::map<std::string, std::size_t> shape;
  for (const auto &[name, bytes] : contents)
    shape[name] = name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0
                      ? static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'))
                      : 0;
  return shape;
}

TEST(ReliabilityOutputs, KilledServoRunsLeaveTheVideoAndTheResultsWhole)
{
  const test::ScratchDirectory dir("sigkill-servo");
  const fs::path out = dir / "run", video = dir / "loop.avi";
  const auto servo = [&](const fs::path &to, const fs::path &avi) {
    return std::vector<std::string>{"servo", "--marker", "color", "--motion", kMotion, "--dt", "0.05", "--tau",
                                    "0.003", "--video", avi.string(), "--out", to.string()};
  };
  std::vector<std::string> first = servo(out, video);
  first.insert(first.end(), {"--points", "1"});
  ASSERT_FALSE(run_and_kill(first, [] { return false; }));
  ASSERT_FALSE(run_and_kill(servo(dir / "reference", dir / "reference.avi"), [] { return false; }));
  const auto complete = shape_of(test::directory_contents(dir / "reference"));
  ASSERT_GE(complete.size(), 7u);  // four CSVs and three plots
  auto before = test::directory_contents(out);
  auto video_before = test::read_file(video);
  std::size_t killed = 0, failures = 0;
  const std::vector<std::function<bool()>> moments{
      [&] { return fs::exists(temporary_video(video)); },               // while the loop runs
      [&] { return fs::exists(staging_of(out) / "joint_limits.csv"); },  // while the plots are drawn
  };
  for (const auto &moment : moments) {
    killed += run_and_kill(servo(out, video), moment) ? 1 : 0;
    const auto now = test::directory_contents(out);
    const std::string video_now = test::read_file(video);
    const bool ok = (now == before || shape_of(now) == complete) &&
                    (video_now == video_before || complete_avi(video_now));
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << "after a kill: " << now.size() << " files, video " << video_now.size() << " bytes";
    before = now;
    video_before = video_now;
  }
  EXPECT_GE(killed, 1u);
  std::cout << "checked " << moments.size() << " runs of vservo servo --video killed (SIGKILL) in the loop and "
            << "while plotting: the results and the video were the earlier or the new complete ones, " << failures
            << " failures\n";
}

}  // namespace
}  // namespace vservo
