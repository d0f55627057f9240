// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What the live-use tests (camera, window, calibration) share: frames of the colour
// marker, a video of them, a private Xvfb server, a window's screenshot written out, and vservo
// running in the background.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <visp3/core/vpImageConvert.h>

#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include "support/CommandRunner.h"
#include <vservo/synth/SyntheticScene.h>

extern char **environ;

namespace vservo::test {

/// `count` renders of the colour marker (1024 x 768 BGR), moving across the image and turning.
inline std::vector<cv::Mat> colour_marker_frames(int count)
{
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::color), draw_default_background());
  std::vector<cv::Mat> frames;
  for (int k = 0; k < count; ++k) {
    const MarkerView view{{460.0 + 12.0 * k, 360.0 + 6.0 * k}, 0.55 + 0.01 * k, -20.0 + 5.0 * k, 5.0, -5.0};
    frames.push_back(scene.render(view, {}, static_cast<std::uint64_t>(k), "f").image);
  }
  return frames;
}

/// `frames` repeated in order up to `total` frames, as an MJPG AVI; false when OpenCV cannot write one.
inline bool write_video(const std::filesystem::path &path, const std::vector<cv::Mat> &frames, int total)
{
  cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, frames.front().size());
  if (!writer.isOpened())
    return false;
  for (int k = 0; k < total; ++k)
    writer.write(frames[static_cast<std::size_t>(k) % frames.size()]);
  return true;
}

/// A window's screenshot as a PNG at `path`, to look at when its test fails.
inline void write_screenshot(const vpImage<vpRGBa> &shown, const std::filesystem::path &path)
{
  cv::Mat bgr;
  vpImageConvert::convert(shown, bgr);
  cv::imwrite(path.string(), bgr);
}

/// Starts `argv_text` (argv[0] the program's path) with `actions`; the child's pid, -1 on failure.
inline pid_t spawn(std::vector<std::string> argv_text, const posix_spawn_file_actions_t &actions)
{
  std::vector<char *> argv;
  for (std::string &a : argv_text)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  return posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0 ? pid : -1;
}

/// vservo running in the background, its stdout and stderr going to `log`.
class BackgroundVservo {
public:
  BackgroundVservo(const std::vector<std::string> &arguments, const std::filesystem::path &log)
  {
    std::vector<std::string> argv{VSERVO_VSERVO_BINARY};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_ = spawn(argv, actions);
    posix_spawn_file_actions_destroy(&actions);
  }
  ~BackgroundVservo()
  {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  BackgroundVservo(const BackgroundVservo &) = delete;
  BackgroundVservo &operator=(const BackgroundVservo &) = delete;

  pid_t pid() const { return pid_; }
  bool running()
  {
    if (pid_ <= 0 || exited_)
      return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    return !exited_;
  }
  /// Waits for the end; the exit code, -1 after a signal.
  int wait()
  {
    if (pid_ > 0 && !exited_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      exited_ = true;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    return exit_code_;
  }

private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
};

/// An Xvfb server of the test's own on a display number it picks itself (-displayfd), so
/// parallel tests and a desktop never collide; stopped by the destructor.
class XvfbServer {
public:
  static constexpr const char *kBinary = "/usr/bin/Xvfb";

  XvfbServer()
  {
    if (!std::filesystem::exists(kBinary))
      return;
    int ready[2];
    if (::pipe(ready) != 0)
      return;
    const std::string fd = std::to_string(ready[1]);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addclose(&actions, ready[0]);
    // -noreset: without it the server resets when its last client leaves, and vpDisplayX,
    // which connects once to measure the screen and again for the window, can land in the reset.
    pid_ = spawn({kBinary, "-displayfd", fd, "-screen", "0", "2100x1600x24", "-nolisten", "tcp", "-noreset"}, actions);
    posix_spawn_file_actions_destroy(&actions);
    ::close(ready[1]);
    if (pid_ < 0) {
      ::close(ready[0]);
      return;
    }
    // Xvfb writes its display number once it accepts connections.
    pollfd wait_for{ready[0], POLLIN, 0};
    std::string number;
    char c = 0;
    while (::poll(&wait_for, 1, 30000) > 0 && ::read(ready[0], &c, 1) == 1 && c != '\n')
      number += c;
    ::close(ready[0]);
    if (!number.empty())
      display_ = ":" + number;
  }
  ~XvfbServer()
  {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  XvfbServer(const XvfbServer &) = delete;
  XvfbServer &operator=(const XvfbServer &) = delete;

  /// ":N", or empty when Xvfb is not installed or did not start.
  const std::string &display() const { return display_; }

private:
  pid_t pid_ = -1;
  std::string display_;
};

}  // namespace vservo::test
