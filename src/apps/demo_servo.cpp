// SPDX-License-Identifier: GPL-2.0-or-later
// vservo-demo-<marker>: the closed loop for one marker on the project's fast motion, with
// tau measured on this machine and dt chosen from it (`vservo servo --dt auto --tau auto`),
// the feed-forward delay compensation, a video, and a ViSP window when there is a display
// (DISPLAY or WAYLAND_DISPLAY set).
// Writes out/demo-<marker>/ under the current directory, or the --out folder given; the video
// goes there too unless --video is given. Extra arguments are passed on to `vservo servo`
// (e.g. --predict none, --points 2).

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apps/Commands.h"
#include "apps/ShareDirectory.h"
#include <vservo/core/TextWrap.h>
#include <vservo/io/CommandLine.h>

namespace {

/// The first of `args` that names `option` (as `--option` or `--option=VALUE`), or args.end().
std::vector<std::string>::const_iterator find_option(const std::vector<std::string> &args, const std::string &option)
{
  const std::string with_value = option + "=";
  return std::find_if(args.begin(), args.end(),
                      [&](const std::string &arg) { return arg == option || arg.rfind(with_value, 0) == 0; });
}

/// True when `option` is among `args`, as `--option`, `--option VALUE` or `--option=VALUE`.
bool is_given(const std::vector<std::string> &args, const std::string &option)
{
  return find_option(args, option) != args.end();
}

/// The value given to `option` in `args`, if any (the servo parser refuses it given twice).
std::optional<std::string> given_value(const std::vector<std::string> &args, const std::string &option)
{
  const auto it = find_option(args, option);
  if (it == args.end())
    return std::nullopt;
  if (*it != option)
    return it->substr(option.size() + 1);
  if (std::next(it) == args.end())
    return std::nullopt;
  return *std::next(it);
}

}  // namespace

int main(int argc, char **argv)
{
  const std::string marker = VSERVO_DEMO_MARKER;
  const std::vector<std::string> extra(argv + 1, argv + argc);
  const std::string out = given_value(extra, "--out").value_or("out/demo-" + marker);
  // The project's fast motion, installed under share/vservo; not needed when --motion is given.
  std::string motion = "motions/fast.txt";
  if (!is_given(extra, "--motion")) {
    try {
      motion = vservo::cli::share_file(motion).string();
    } catch (const std::exception &e) {
      std::cerr << "vservo-demo-" << marker << ": error: " << e.what() << '\n';
      return 1;
    }
  }
  if (!extra.empty() && (extra.front() == "--help" || extra.front() == "-h")) {
    std::cout << "usage: vservo-demo-" << marker << " [vservo servo options]\n\n"
              << vservo::wrap_text("Runs `vservo servo --marker " + marker + " --motion " + motion +
                                       " --dt auto --tau auto --predict ff --video " + out +
                                       "/loop.avi --display --out " + out + "` (options given here override these).",
                                   vservo::help_width())
              << '\n';
    return 0;
  }
  // The demo's choices as (option, value) pairs; an option given on the command line replaces its pair.
  const std::vector<std::pair<std::string, std::string>> defaults{
      {"--marker", marker},  {"--motion", motion},
      {"--dt", "auto"},      {"--tau", "auto"},
      {"--predict", "ff"},   {"--video", out + "/loop.avi"},
      {"--display", ""},     {"--out", out}};
  const bool has_display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
  std::vector<std::string> args;
  for (const auto &[option, value] : defaults) {
    if (is_given(extra, option) || (option == "--display" && !has_display))
      continue;
    args.push_back(option);
    if (!value.empty())
      args.push_back(value);
  }
  args.insert(args.end(), extra.begin(), extra.end());
  try {
    return vservo::cli::run_servo(args);
  } catch (const vservo::cli::UsageError &e) {
    std::cerr << "vservo-demo-" << marker << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "vservo-demo-" << marker << ": error: " << e.what() << '\n';
    return 1;
  }
}
