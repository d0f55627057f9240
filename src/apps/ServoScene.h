// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// One run of `vservo servo` (and of vservo.servo in Python) from its ServoRequest: the marker's
// artwork and detector, the image source (the rendered scene or a camera), the loop's timing,
// the loop itself and the files it writes.

#include <cstddef>
#include <memory>
#include <optional>

#include "apps/ServoRequest.h"
#include <vservo/features/MarkerDetector.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/CameraImageSource.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo::cli {

class ServoScene {
public:
  /// Loads the artwork, the desired features (--desired), the detector and the motion or the
  /// camera, and sets the loop's dt and tau: as given, or measured and chosen (`auto`), which
  /// is said on standard output. Throws as the command reports.
  explicit ServoScene(const ServoRequest &request);
  ServoScene(const ServoScene &) = delete;
  ServoScene &operator=(const ServoScene &) = delete;

  /// The loop's options, dt and tau chosen.
  const ClosedLoopOptions &options() const { return options_; }
  /// The motion's pose count; nullopt for a camera, which runs until it ends.
  std::optional<std::size_t> motion_poses() const;

  /// Runs the loop over the motion, or the dry run over the camera's frames until they end
  /// or Ctrl-C.
  LoopRun run(const LoopObserver &observer = {});

  /// Stages steps.csv, summary.csv, limits.csv, servo_points.csv, targets.csv and
  /// joint_limits.csv of `run` in `out` (the plots and the commit are the caller's).
  void write(const OutputDirectory &out, const LoopRun &run) const;

private:
  Plate plate() const;

  MarkerArtwork artwork_;
  ClosedLoopOptions options_;
  std::unique_ptr<MarkerDetector> detector_;
  std::optional<CameraImageSource> camera_;
  std::optional<MarkerMotion> motion_;
  std::optional<SceneRenderer> renderer_;
};

}  // namespace vservo::cli
