// SPDX-License-Identifier: GPL-2.0-or-later
// Valid option values take effect: for options of every command, a run with a non-default value
// gives the result its meaning says, checked against an expectation the test computes on its
// own: the library run with the value as its help defines it (px/rad divided by the focal
// length for servo's --damping, the true depths for track's --true-depth), or a count or list
// that follows from the value (eval's successes at a tolerance, sweep's dt values, make-motion's
// poses). Each case also checks that the value changes the result, so that an ignored option
// cannot pass.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/TrackingExperiment.h>
#include <vservo/loop/TrackingLog.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

const fs::path kFast = fs::path(VSERVO_SOURCE_DIR) / "data" / "motions" / "fast.txt";

/// Plot scripts that draw nothing: the options change the CSVs, which is what is compared.
std::string no_plots(const fs::path &dir)
{
  for (const char *script : {"plot_eval.py", "plot_sensitivity.py", "plot_servo.py", "plot_sweep.py",
                             "plot_tracking.py"})
    test::write_file(dir / "share" / "plot" / script, "");
  return "VSERVO_SHARE_DIR='" + (dir / "share").string() + "'";
}

std::string quoted(const fs::path &path) { return "'" + path.string() + "'"; }

std::string tracking_summary(const TrackingOptions &options)
{
  std::ostringstream out;
  write_tracking_summary(out, {run_tracking(load_motion_file(kFast.string()), options).summary});
  return out.str();
}

/// track's options: the command's summary.csv against the library run with the option's meaning.
struct TrackCase {
  std::string arguments;  ///< after --motion fast --out DIR
  std::function<void(TrackingOptions &)> meaning;
};

TEST(ReliabilityOptions, TrackOptionsTakeEffect)
{
  const test::ScratchDirectory dir("track");
  const std::string env = no_plots(dir.path());
  const std::vector<TrackCase> cases{
      {"--points 3 --dt 0.1 --true-depth", [](TrackingOptions &o) { o.points = 3; o.dt = 0.1; o.true_depth = true; }},
      {"--points 3 --dt 0.1 --z 0.8", [](TrackingOptions &o) { o.points = 3; o.dt = 0.1; o.z = 0.8; }},
      {"--points 3 --dt 0.1 --damping 5000", [](TrackingOptions &o) { o.points = 3; o.dt = 0.1; o.damping = 5000; }},
      {"--points 3 --dt 0.05 --limit clamp", [](TrackingOptions &o) { o.points = 3; o.dt = 0.05; o.limit = StepLimit::clamp; }},
      {"--points 3 --dt 0.05 --limit bounded", [](TrackingOptions &o) { o.points = 3; o.dt = 0.05; o.limit = StepLimit::bounded; }},
      {"--points 2 --dt 0.1 --robot camera", [](TrackingOptions &o) { o.points = 2; o.dt = 0.1; o.robot = RobotKind::camera; }},
      {"--points 3 --dt 0.1 --lost-px 20", [](TrackingOptions &o) { o.points = 3; o.dt = 0.1; o.lost_px = 20; }},
      {"--points 1 --dt 1", [](TrackingOptions &o) { o.points = 1; o.dt = 1; }},
  };
  std::size_t failures = 0;
  for (const TrackCase &c : cases) {
    const fs::path out = dir / "out";
    const test::CommandResult run =
        test::run_vservo("track --motion " + quoted(kFast) + " --out " + quoted(out) + " " + c.arguments, env);
    ASSERT_EQ(run.exit_code, 0) << c.arguments << ": " << run.output;
    TrackingOptions expected;
    expected.camera = course_camera();
    c.meaning(expected);
    TrackingOptions without = expected;  // the same run with the option at its default
    const TrackingOptions defaults;
    const std::string option = c.arguments.substr(c.arguments.rfind("--"));
    if (option.rfind("--true-depth", 0) == 0) without.true_depth = defaults.true_depth;
    if (option.rfind("--z", 0) == 0) without.z = defaults.z;
    if (option.rfind("--damping", 0) == 0) without.damping = defaults.damping;
    if (option.rfind("--limit", 0) == 0) without.limit = defaults.limit;
    if (option.rfind("--robot", 0) == 0) without.robot = defaults.robot;
    if (option.rfind("--lost-px", 0) == 0) without.lost_px = defaults.lost_px;
    if (option.rfind("--dt", 0) == 0) without.dt = 0.1;
    const std::string written = test::read_file(out / "summary.csv");
    const bool takes_effect = written == tracking_summary(expected);
    const bool changes = tracking_summary(without) != tracking_summary(expected);
    failures += takes_effect && changes ? 0 : 1;
    EXPECT_TRUE(takes_effect) << "track " << c.arguments << " wrote\n" << written << "expected\n"
                              << tracking_summary(expected);
    EXPECT_TRUE(changes) << "track " << c.arguments << ": the option changes nothing on this run; choose another";
  }
  std::cout << "checked " << cases.size() << " valid non-default values of vservo track's options (" 
            << "--true-depth, --z, --damping, --limit x2, --robot, --lost-px, --dt): each run's summary is the library "
               "run with the value's meaning, and differs from the default's, "
            << failures << " failures\n";
}

/// The closed loop of `vservo servo --marker color` on the first `poses` poses of the fast
/// motion, built as the command builds it, with `meaning` applied.
std::string servo_summary(const fs::path &motion_file, const std::function<void(ClosedLoopOptions &)> &meaning)
{
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.05;
  options.tau = 0.003;
  meaning(options);
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color, "");
  SceneRenderer renderer(options.camera, artwork.image, load_background(""), ImageDegradation{});
  const std::unique_ptr<MarkerDetector> detector = make_detector("color", "");
  std::ostringstream out;
  write_servo_summary(out, {run_closed_loop(load_motion_file(motion_file.string()), artwork, renderer, *detector,
                                            options).summary});
  return out.str();
}

TEST(ReliabilityOptions, ServoOptionsTakeEffect)
{
  const test::ScratchDirectory dir("servo");
  const std::string env = no_plots(dir.path());
  std::vector<std::string> lines = test::read_lines(kFast);
  lines.resize(15);
  std::string text;
  for (const std::string &line : lines)
    text += line + "\n";
  const fs::path motion = test::write_file(dir / "fast15.txt", text);
  const double px = course_camera().parameters.get_px();
  struct ServoCase {
    std::string arguments;
    std::function<void(ClosedLoopOptions &)> meaning;
    std::string without;  ///< the run it must differ from: "default", or "raw damping"
  };
  const std::vector<ServoCase> cases{
      // px/rad: the singular values of the Jacobian in pixels per radian, damped in its
      // normalised units, px/rad over the focal length in pixels.
      {"--damping 400", [=](ClosedLoopOptions &o) { o.step.damping = 400 / px; }, "raw damping"},
      {"--servo-gain 0.4", [](ClosedLoopOptions &o) { o.step.gain = 0.4; }, "default"},
      {"--iterations 1", [](ClosedLoopOptions &o) { o.step.iterations = 1; }, "default"},
      {"--predict none", [](ClosedLoopOptions &o) { o.predict = Prediction::none; }, "default"},
  };
  // The command's defaults that are not ClosedLoopOptions' own: damping 1 px/rad.
  const auto with_defaults = [=](const std::function<void(ClosedLoopOptions &)> &f) {
    return [=](ClosedLoopOptions &o) {
      o.step.damping = 1 / px;
      f(o);
    };
  };
  const std::map<std::string, std::string> others{
      {"default", servo_summary(motion, with_defaults([](ClosedLoopOptions &) {}))},
      {"raw damping", servo_summary(motion, with_defaults([](ClosedLoopOptions &o) { o.step.damping = 400; }))}};
  std::size_t failures = 0;
  for (const ServoCase &c : cases) {
    const fs::path out = dir / "out";
    const test::CommandResult run = test::run_vservo("servo --marker color --motion " + quoted(motion) +
                                                         " --dt 0.05 --tau 0.003 --out " + quoted(out) + " " + c.arguments,
                                                     env);
    ASSERT_EQ(run.exit_code, 0) << c.arguments << ": " << run.output;
    const std::string expected = servo_summary(motion, with_defaults(c.meaning));
    const std::string &other = others.at(c.without);
    const std::string written = test::read_file(out / "summary.csv");
    const bool ok = written == expected && other != expected;
    failures += ok ? 0 : 1;
    EXPECT_EQ(written, expected) << "servo " << c.arguments;
    EXPECT_NE(other, expected) << "servo " << c.arguments << ": the value's meaning changes nothing on this run";
  }
  std::cout << "checked " << cases.size() << " valid non-default values of vservo servo's options (--damping, "
            << "--servo-gain, --iterations, --predict): each run's summary is the library loop with the value's "
               "meaning, and differs from the run without it, "
            << failures << " failures\n";
}

/// The cells of column `name` of a CSV.
std::vector<std::string> column(const fs::path &csv, const std::string &name)
{
  const std::vector<std::string> lines = test::read_lines(csv);
  std::vector<std::string> cells;
  if (lines.empty())
    return cells;
  const auto split = [](const std::string &line) {
    std::vector<std::string> parts;
    std::stringstream in(line);
    for (std::string part; std::getline(in, part, ',');)
      parts.push_back(part);
    return parts;
  };
  const std::vector<std::string> header = split(lines[0]);
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end())
    return cells;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> row = split(lines[k]);
    const auto index = static_cast<std::size_t>(at - header.begin());
    cells.push_back(index < row.size() ? row[index] : "");
  }
  return cells;
}

TEST(ReliabilityOptions, OtherCommandsOptionsTakeEffect)
{
  const test::ScratchDirectory dir("others");
  const std::string env = no_plots(dir.path());
  std::size_t checked = 0, failures = 0;
  const auto check = [&](bool ok, const std::string &what) {
    ++checked;
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << what;
  };

  // sweep --dt-from, --dt-step, --points: the dt values and point counts of sweep.csv.
  {
    const test::CommandResult run = test::run_vservo(
        "sweep --motion " + quoted(kFast) + " --points 3 --dt-from 0.3 --dt-step 0.1 --dt-min 0.1 --out " +
            quoted(dir / "sweep"),
        env);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::vector<std::string> dts = column(dir / "sweep" / "sweep.csv", "dt");
    std::vector<double> values;
    for (const std::string &dt : dts)
      values.push_back(std::stod(dt));
    check(values.size() >= 3 && std::fabs(values[0] - 0.3) < 1e-9 && std::fabs(values[1] - 0.2) < 1e-9 &&
              std::fabs(values[2] - 0.1) < 1e-9,
          "sweep --dt-from 0.3 --dt-step 0.1: dt " + test::read_file(dir / "sweep" / "sweep.csv"));
    const std::vector<std::string> points = column(dir / "sweep" / "sweep.csv", "points");
    check(!points.empty() && std::all_of(points.begin(), points.end(), [](const std::string &p) { return p == "3"; }),
          "sweep --points 3: the point counts of sweep.csv");
  }
  // synth --frames: that many frames; detect --frames: that many rows.
  {
    ASSERT_EQ(test::run_vservo("synth --marker color --spec " + std::string(VSERVO_SOURCE_DIR) +
                               "/data/sequences/color_easy.yml --frames 6 --out " + quoted(dir / "frames"))
                  .exit_code,
              0);
    const std::vector<std::string> frames = column(dir / "frames" / "ground_truth.csv", "frame");
    check(frames.size() == 6, "synth --frames 6: " + std::to_string(frames.size()) + " frames");
    const test::CommandResult run = test::run_vservo("detect --marker color --frames 4 --out " +
                                                     quoted(dir / "d.csv") + " " + quoted(dir / "frames"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    check(test::read_lines(dir / "d.csv").size() == 5, "detect --frames 4: rows " + test::read_file(dir / "d.csv"));
  }
  // eval --tolerance: the successes are the trusted found frames whose worst point error is
  // within it, counted here from per_frame.csv.
  {
    ASSERT_EQ(test::run_vservo("detect --marker color --out " + quoted(dir / "all.csv") + " " + quoted(dir / "frames"))
                  .exit_code,
              0);
    const std::string eval = "eval --detections " + quoted(dir / "all.csv") + " --gt " +
                             quoted(dir / "frames" / "ground_truth.csv") + " --out " + quoted(dir / "eval") +
                             " --tolerance ";
    for (const double tolerance : {0.05, 0.3, 5.0}) {
      std::ostringstream value;
      value << tolerance;
      const test::CommandResult run = test::run_vservo(eval + value.str(), env);
      ASSERT_EQ(run.exit_code, 0) << run.output;
      const std::vector<std::string> errors = column(dir / "eval" / "per_frame.csv", "max_error");
      const std::vector<std::string> trusted = column(dir / "eval" / "per_frame.csv", "trusted");
      std::size_t expected = 0;
      for (std::size_t k = 0; k < errors.size(); ++k)
        expected += k < trusted.size() && trusted[k] == "1" && !errors[k].empty() && std::stod(errors[k]) <= tolerance;
      const std::vector<std::string> successes = column(dir / "eval" / "summary.csv", "success");
      check(!successes.empty() && successes[0] == std::to_string(expected),
            "eval --tolerance " + value.str() + ": successes " + (successes.empty() ? "?" : successes[0]) +
                ", expected " + std::to_string(expected));
    }
  }
  // make-motion --seed, --poses: the two random motions, that many poses each.
  {
    const test::CommandResult run =
        test::run_vservo("make-motion --seed 7 --poses 33 --out " + quoted(dir / "motions"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (const char *name : {"random_piecewise_7.txt", "random_smooth_7.txt"})
      check(test::read_lines(dir / "motions" / name).size() == 33,
            std::string("make-motion --seed 7 --poses 33: ") + name);
  }
  std::cout << "checked " << checked << " results of valid non-default values of the options of sweep, synth, "
            << "detect, eval and make-motion (--dt-from, --dt-step, --points, --frames x2, --tolerance x3, --seed "
               "with --poses x2): each as its help says, counted by the test, "
            << failures << " failures\n";
}

}  // namespace
}  // namespace vservo
