// SPDX-License-Identifier: GPL-2.0-or-later
// A run that does not finish its whole set of files leaves the previous complete output exactly
// as it was and exits non-zero: for every command that writes files, under each fault that can
// cut a run short (Ctrl-C to the process group while it works or while its plot script runs, a
// plot script that fails, a full disk: a file-size limit with SIGXFSZ ignored, so that writes
// come back short; a video that cannot be written).

#include <algorithm>
#include <chrono>
#include <csignal>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/CommandRunner.h"
#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"

extern char **environ;

namespace vservo {
namespace {

namespace fs = std::filesystem;

/// A fault put on one run of vservo.
struct Fault {
  std::string name;
  std::optional<fs::path> share_dir;     ///< VSERVO_SHARE_DIR: plot scripts of the test's own
  std::optional<rlim_t> file_size_limit;  ///< RLIMIT_FSIZE, SIGXFSZ ignored
  std::function<bool()> interrupt_when;   ///< SIGINT to the process group once it holds
};

struct Outcome {
  bool interrupted = false;  ///< the SIGINT was sent while the run was going
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  std::string output;
};

/// Runs vservo with `args` in a process group of its own under `fault`; stdout and stderr go
/// through a pipe (a file-size limit does not apply to it).
Outcome run_with_fault(const std::vector<std::string> &args, const Fault &fault)
{
  std::vector<std::string> argv_text = test::vservo_argv(args);
  const std::vector<char *> argv = test::c_strings(argv_text);
  std::vector<std::string> env_text;
  for (char **e = environ; *e; ++e)
    if (std::string(*e).rfind("VSERVO_SHARE_DIR=", 0) != 0)
      env_text.emplace_back(*e);
  if (fault.share_dir)
    env_text.push_back("VSERVO_SHARE_DIR=" + fault.share_dir->string());
  const std::vector<char *> envp = test::c_strings(env_text);

  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0)
    return {};
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::setpgid(0, 0);
    ::dup2(pipe_fds[1], 1);
    ::dup2(pipe_fds[1], 2);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    if (fault.file_size_limit) {
      ::signal(SIGXFSZ, SIG_IGN);
      const struct rlimit limit{*fault.file_size_limit, *fault.file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::close(pipe_fds[1]);
  Outcome outcome;
  std::thread reader([&] {
    char buffer[4096];
    for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
      outcome.output.append(buffer, static_cast<std::size_t>(n));
  });
  int status = 0;
  bool done = false;
  if (fault.interrupt_when) {
    // Bounded only so that a hung child cannot outlive the test (ctest's TIMEOUT bounds it too).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (!done && std::chrono::steady_clock::now() < give_up) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        done = true;
      } else if (fault.interrupt_when()) {
        ::kill(-pid, SIGINT);
        outcome.interrupted = true;
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    if (!outcome.interrupted && !done)
      ::kill(-pid, SIGKILL);
  }
  if (!done)
    ::waitpid(pid, &status, 0);
  reader.join();
  ::close(pipe_fds[0]);
  outcome.exited = WIFEXITED(status);
  outcome.exit_code = outcome.exited ? WEXITSTATUS(status) : -1;
  outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return outcome;
}

/// The files under `dir` a user sees (relative path -> bytes): hidden entries, a killed run's
/// staging directory or temporary, left out.
std::map<std::string, std::string> visible_contents(const fs::path &dir)
{
  std::map<std::string, std::string> contents;
  for (const auto &[name, bytes] : test::directory_contents(dir)) {
    bool hidden = false;
    for (const fs::path &part : fs::path(name))
      hidden = hidden || part.string().front() == '.';
    if (!hidden)
      contents[name] = bytes;
  }
  return contents;
}

/// True when a file whose name starts with `prefix` under `dir` (at any depth) has at least
/// `lines` lines, or at least `lines` files lie in a directory with that prefix.
bool progress_seen(const fs::path &dir, const std::string &prefix, std::size_t lines)
{
  std::error_code error;
  for (fs::recursive_directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (it->path().filename().string().rfind(prefix, 0) != 0)
      continue;
    if (it->is_directory(error)) {
      std::size_t files = 0;
      for (fs::directory_iterator f(it->path(), error); !error && f != fs::directory_iterator(); f.increment(error))
        ++files;
      if (files >= lines)
        return true;
    } else if (test::read_lines(it->path()).size() >= lines) {
      return true;
    }
  }
  return false;
}

/// Plot scripts that fail, that wait (to be interrupted) or that draw nothing, each in a share
/// directory of its own; the other data files are found in the build tree's (ShareDirectory.h).
fs::path fake_plots(const fs::path &dir, const std::string &body)
{
  for (const char *script : {"plot_eval.py", "plot_sensitivity.py", "plot_servo.py", "plot_sweep.py",
                             "plot_tracking.py"})
    test::write_file(dir / "plot" / script, body);
  return dir;
}

/// A command that writes files: its arguments, given the scratch directory (inputs in
/// `inputs/`, outputs under `results/`), and what to watch for an interrupt while it works.
struct Writer {
  std::string name;
  std::function<std::vector<std::string>(const fs::path &dir)> args;
  bool plots = false;
  std::string work_prefix;  ///< a temporary or staging name that grows while it works ("" : too fast to interrupt)
  std::size_t work_lines = 0;
  rlim_t disk_bytes = 3000;  ///< a file-size limit the command's own files exceed
};

const std::string kSpec = std::string(VSERVO_SOURCE_DIR) + "/data/sequences/color_easy.yml";

std::vector<Writer> writers()
{
  const auto motion = [](const fs::path &d) { return (d / "inputs" / "short.txt").string(); };
  const auto servo = [=](const fs::path &d) {
    return std::vector<std::string>{"servo", "--marker", "color", "--motion", motion(d), "--dt", "0.05",
                                    "--tau", "0.003", "--out", (d / "results" / "run").string()};
  };
  return {
      {"detect (files)", [](const fs::path &d) {
         return std::vector<std::string>{"detect", "--marker", "color", "--out", (d / "results" / "d.csv").string(),
                                         (d / "inputs" / "frames").string()};
       }, false, ".d.partial-", 3, 1000},
      {"detect --annotate", [](const fs::path &d) {
         return std::vector<std::string>{"detect", "--marker", "color", "--annotate", (d / "results" / "ann").string(),
                                         "--out", (d / "results" / "d.csv").string(), (d / "inputs" / "frames").string()};
       }, false, ".ann.staging-", 3, 20000},
      {"eval", [](const fs::path &d) {
         return std::vector<std::string>{"eval", "--detections", (d / "inputs" / "d.csv").string(), "--gt",
                                         (d / "inputs" / "frames" / "ground_truth.csv").string(), "--out",
                                         (d / "results" / "eval").string()};
       }, true, "", 0, 1000},
      {"track", [=](const fs::path &d) {
         return std::vector<std::string>{"track", "--motion", motion(d), "--points", "3", "--dt", "0.1", "--out",
                                         (d / "results" / "track").string()};
       }, true, "", 0, 1000},
      {"servo", servo, true, "", 0, 1000},
      {"servo --video", [=](const fs::path &d) {
         std::vector<std::string> args = servo(d);
         args.insert(args.end(), {"--video", (d / "results" / "loop.avi").string()});
         return args;
       }, true, ".loop.partial-", 0, 20000},
      {"sweep", [=](const fs::path &d) {
         return std::vector<std::string>{"sweep", "--motion", motion(d), "--points", "1", "--dt-from", "0.2", "--out",
                                         (d / "results" / "sweep").string()};
       }, true, "", 0, 300},
      {"synth", [](const fs::path &d) {
         return std::vector<std::string>{"synth", "--marker", "color", "--spec", kSpec, "--frames", "30", "--out",
                                         (d / "results" / "synth").string()};
       }, false, ".synth.staging-", 3, 20000},
      {"sensitivity", [](const fs::path &d) {
         return std::vector<std::string>{"sensitivity", "--marker", "color", "--factors", "gain", "--samples", "1",
                                         "--out", (d / "results" / "sens").string()};
       }, true, "", 0, 200},
      {"make-motion", [](const fs::path &d) {
         return std::vector<std::string>{"make-motion", "--out", (d / "results" / "motions").string()};
       }, false, "", 0, 3000},
      {"texture", [](const fs::path &d) {
         return std::vector<std::string>{"texture", "--marker", "color", "--out", (d / "results" / "art.png").string(),
                                         "--print", (d / "results" / "art.pdf").string()};
       }, false, "", 0, 2000},
  };
}

TEST(ReliabilityFaults, AnIncompleteRunLeavesThePreviousOutputAndFails)
{
  const test::ScratchDirectory dir("faults");
  // Inputs: a short motion, 30 rendered frames with their ground truth, their detections.
  {
    std::vector<std::string> lines = test::read_lines(std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt");
    lines.resize(6);
    std::string text;
    for (const std::string &line : lines)
      text += line + "\n";
    test::write_file(dir / "inputs" / "short.txt", text);
    ASSERT_EQ(test::run_vservo("synth --marker color --spec " + kSpec + " --frames 30 --out '" +
                               (dir / "inputs" / "frames").string() + "'").exit_code, 0);
    ASSERT_EQ(test::run_vservo("detect --marker color --out '" + (dir / "inputs" / "d.csv").string() + "' '" +
                               (dir / "inputs" / "frames").string() + "'").exit_code, 0);
  }
  const fs::path plot_started = dir / "plot-started";
  const fs::path failing = fake_plots(dir / "share-failing", "import sys\nsys.exit(3)\n");
  const fs::path waiting = fake_plots(dir / "share-waiting", "import time\nopen('" + plot_started.string() +
                                                                 "', 'w').close()\ntime.sleep(120)\n");
  const fs::path silent = fake_plots(dir / "share-silent", "");

  std::size_t runs = 0, failures = 0;
  std::map<std::string, int> per_fault;
  for (const Writer &w : writers()) {
    const fs::path results = dir / "results";
    fs::remove_all(results);
    fs::create_directories(results);
    // Plot scripts that draw nothing, here and under a full disk: matplotlib's start would
    // take most of the test's time, and a plot that fails is a fault of its own below.
    const Outcome first = run_with_fault(w.args(dir.path()), {"none", silent, std::nullopt, nullptr});
    ASSERT_EQ(first.exit_code, 0) << w.name << ": " << first.output;
    const auto previous = visible_contents(results);
    ASSERT_FALSE(previous.empty()) << w.name;

    std::vector<Fault> faults;
    if (!w.work_prefix.empty())
      faults.push_back({"Ctrl-C while it works", std::nullopt, std::nullopt,
                        [&] { return progress_seen(results, w.work_prefix, w.work_lines); }});
    if (w.plots) {
      faults.push_back({"Ctrl-C while it plots", waiting, std::nullopt, [&] { return fs::exists(plot_started); }});
      faults.push_back({"a failing plot script", failing, std::nullopt, nullptr});
    }
    // For servo --video the video is the first file over the limit: a video that cannot be written.
    faults.push_back({"a full disk", silent, w.disk_bytes, nullptr});
    if (w.name == "servo --video")
      faults.push_back({"a video in a missing directory", silent, std::nullopt, nullptr});
    for (const Fault &fault : faults) {
      std::vector<std::string> args = w.args(dir.path());
      if (fault.name == "a video in a missing directory")
        std::replace(args.begin(), args.end(), (dir / "results" / "loop.avi").string(),
                     (dir / "results" / "missing" / "loop.avi").string());
      fs::remove(plot_started);
      const Outcome outcome = run_with_fault(args, fault);
      ++runs;
      ++per_fault[fault.name];
      const bool failed = outcome.exited ? outcome.exit_code != 0 : outcome.signal != 0;
      const bool unchanged = visible_contents(results) == previous;
      const bool ok = failed && unchanged && (!fault.interrupt_when || outcome.interrupted);
      failures += ok ? 0 : 1;
      EXPECT_TRUE(ok) << w.name << " under " << fault.name << ": "
                      << (outcome.exited ? "exit " + std::to_string(outcome.exit_code)
                                         : "signal " + std::to_string(outcome.signal))
                      << (unchanged ? "" : ", the previous output changed")
                      << (fault.interrupt_when && !outcome.interrupted ? ", ended before the interrupt" : "") << "\n"
                      << outcome.output;
      // A write of the command's own, or one of its plot script's.
      if (outcome.exited && fault.file_size_limit) {
        EXPECT_NE(outcome.output.find(w.name == "servo --video" ? "cannot write the video" : "cannot write"),
                  std::string::npos)
            << w.name << ": " << outcome.output;
      }
      if (fault.share_dir == failing) {
        EXPECT_NE(outcome.output.find("failed (exit status 3"), std::string::npos) << w.name << ": " << outcome.output;
      }
    }
  }
  std::string counts;
  for (const auto &[fault, count] : per_fault)
    counts += (counts.empty() ? "" : ", ") + fault + " " + std::to_string(count);
  std::cout << "checked " << runs << " runs of the " << writers().size()
            << " writing commands cut short (" << counts
            << "): the previous complete output byte-identical and a non-zero exit, " << failures << " failures\n";
}

TEST(ReliabilityFaults, CtrlCOnFileInputSaysTheCsvWasLeftAsItWas)
{
  const test::ScratchDirectory dir("ctrl-c");
  ASSERT_EQ(test::run_vservo("synth --marker color --spec " + kSpec + " --frames 30 --out '" + (dir / "frames").string() +
                             "'").exit_code, 0);
  const fs::path csv = test::write_file(dir / "d.csv", "frame,found,ms,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y\n");
  const Outcome outcome = run_with_fault({"detect", "--marker", "color", "--out", csv.string(), (dir / "frames").string()},
                                         {"Ctrl-C", std::nullopt, std::nullopt,
                                          [&] { return progress_seen(dir.path(), ".d.partial-", 3); }});
  ASSERT_TRUE(outcome.interrupted);
  EXPECT_TRUE(outcome.exited);
  EXPECT_EQ(outcome.exit_code, 128 + SIGINT) << outcome.output;
  EXPECT_NE(outcome.output.find("stopped by Ctrl-C after"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find(csv.string() + " were left as they were"), std::string::npos) << outcome.output;
  EXPECT_EQ(test::read_lines(csv).size(), 1u);
  EXPECT_FALSE(progress_seen(dir.path(), ".d.partial-", 0)) << "the temporary was left";
}

TEST(ReliabilityFaults, TheRowsOfAKilledLiveRunAreNeverRemoved)
{
  const test::ScratchDirectory dir("killed-live");
  const fs::path video = dir / "long.avi";
  ASSERT_TRUE(test::write_video(video, test::colour_marker_frames(4), 400));
  const fs::path out = dir / "live.csv";
  fs::path rows;
  {
    test::BackgroundVservo run({"detect", "--marker", "color", "--camera", video.string(), "--out", out.string()},
                               dir / "log.txt");
    ASSERT_GT(run.pid(), 0);
    rows = dir / (".live.live-" + std::to_string(run.pid()) + ".csv");
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (run.running() && test::read_lines(rows).size() < 4 && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(run.running()) << test::read_file(dir / "log.txt");
    ::kill(run.pid(), SIGKILL);
    run.wait();
  }
  const std::string flushed = test::read_file(rows);
  ASSERT_GE(test::read_lines(rows).size(), 4u);
  // Later runs into the same CSV, live and from files, leave the killed run's rows alone.
  ASSERT_EQ(test::run_vservo("detect --marker color --frames 3 --camera '" + video.string() + "' --out '" +
                             out.string() + "'").exit_code,
            0);
  ASSERT_EQ(test::run_vservo("synth --marker color --spec " + kSpec + " --frames 2 --out '" +
                             (dir / "frames").string() + "'").exit_code,
            0);
  ASSERT_EQ(test::run_vservo("detect --marker color --out '" + out.string() + "' '" + (dir / "frames").string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(test::read_file(rows), flushed) << "the killed live run's rows were removed or changed";
}

}  // namespace
}  // namespace vservo
