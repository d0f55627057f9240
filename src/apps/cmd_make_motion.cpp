// SPDX-License-Identifier: GPL-2.0-or-later
// vservo make-motion: the project's own motion files, from its path generator.

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "apps/Commands.h"
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/core/TextInput.h>
#include <vservo/core/ValidRange.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/MotionGenerator.h>
#include <vservo/sim/Scene.h>

namespace vservo::cli {
namespace {

/// A file load_motion_file accepts: what make-motion may replace.
FileTell motion_file()
{
  return [](const std::filesystem::path &path) {
    try {
      load_motion_file(path);
      return true;
    } catch (const std::runtime_error &) {
      return false;
    }
  };
}

}  // namespace

int run_make_motion(const Arguments &args)
{
  CommandLine cl("make-motion",
                 "Writes DIR/slow.txt, DIR/medium.txt and DIR/fast.txt: the project's marker path\n"
                 "(translation and rotation segments from the marker start pose) sampled into\n"
                 "500, 166 and 49 poses, like the course's slow, medium and fast motions; and\n"
                 "DIR/smooth.txt, DIR/smooth_fast.txt: a smooth path (every coordinate a sine of its own\n"
                 "frequency, depth and rotations included) in 240 and 80 poses. With --seed N it writes\n"
                 "instead DIR/random_piecewise_N.txt and DIR/random_smooth_N.txt: random paths of the same\n"
                 "kinds and extent, in --poses poses.");
  cl.value("out", "DIR", "output directory (the project's own motions are in data/motions)", "motions")
      .value("seed", "N", "write two random motions from this seed instead of the project's", std::nullopt, true)
      .within(valid::seed)
      .value("poses", "N", "poses of each of the two random motions", "120")
      .within({2.0, static_cast<double>(kMaxWorkItems), ""});
  if (!cl.parse(args))
    return 0;
  const std::filesystem::path out_dir = cl.text("out");
  if (is_standard_stream(out_dir))
    throw UsageError("make-motion: --out -: the motions are files of a directory, which standard output cannot "
                     "hold; give a directory (./- for one named -)");
  if (!cl.given("out"))
    std::cerr << "make-motion: no --out given: writing to " << (std::filesystem::current_path() / out_dir).string()
              << '\n';
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  std::vector<std::pair<std::string, std::vector<XyzRpy>>> motions;
  const long poses = cl.integer("poses");
  if (cl.has("seed")) {
    const long seed = cl.integer("seed");
    const std::string tag = "_" + std::to_string(seed) + ".txt";
    const auto s = static_cast<unsigned int>(seed);
    motions.emplace_back("random_piecewise" + tag, sample_motion(start, random_motion_path(s), static_cast<int>(poses)));
    motions.emplace_back("random_smooth" + tag, sample_smooth_motion(start, random_smooth_path(s), static_cast<int>(poses)));
  } else {
    for (const auto &[name, count] : {std::pair<const char *, int>{"slow", 500}, {"medium", 166}, {"fast", 49}})
      motions.emplace_back(std::string(name) + ".txt", sample_motion(start, project_motion_path(), count));
    for (const auto &[name, count] : {std::pair<const char *, int>{"smooth", 240}, {"smooth_fast", 80}})
      motions.emplace_back(std::string(name) + ".txt", sample_smooth_motion(start, project_smooth_path(), count));
  }
  // File by file, not an OutputDirectory: the folder (data/motions) holds other motions that a
  // swap of the whole folder would take away.
  for (const auto &[name, poses] : motions)
    check_replaceable(out_dir / name, {name, motion_file(), "a motion file"}, "vservo make-motion", "--out");
  // All written before any is renamed: a full disk leaves every earlier motion as it was.
  std::vector<std::unique_ptr<AtomicTextFile>> files;
  for (const auto &[name, poses] : motions) {
    files.push_back(std::make_unique<AtomicTextFile>(out_dir / name));
    write_motion(files.back()->stream(), poses);
  }
  std::vector<AtomicFile *> set;
  for (const std::unique_ptr<AtomicTextFile> &file : files)
    set.push_back(file.get());
  commit_all(set);
  for (std::size_t k = 0; k < motions.size(); ++k)
    std::cout << "wrote " << files[k]->path().string() << " (" << motions[k].second.size() << " poses)\n";
  return 0;
}

}  // namespace vservo::cli
