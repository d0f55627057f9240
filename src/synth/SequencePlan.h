// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A spec turned into frames: the view and imaging conditions of every frame of a synthetic
// sequence. Deterministic: the same spec (and seed) always gives the same plan.

#include <filesystem>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <vservo/synth/SequenceSpec.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {

struct PlannedFrame {
  std::string name;  ///< <prefix>_NNN.png, NNN from 001
  MarkerView view;
  SyntheticConditions conditions;
  bool occluded = false;     ///< an occluder lies over the marker
  bool out_of_view = false;  ///< the centre was moved onto an image border
  /// Fraction of the plate's projected area inside the image, and under the occluders.
  double plate_in_view = 1.0;
  double occluded_fraction = 0.0;
};

/// Every ranged value follows its own slow path through its range (a cosine swing with a
/// seeded phase and rate, `spec.cycles` swings on average); per-frame choices (blur and
/// gradient directions, occluders, out-of-view frames) come from a generator seeded with
/// spec.seed and the frame index. `scene` gives the marker's projected size for occluders
/// and out-of-view placement.
std::vector<PlannedFrame> plan_sequence(const SequenceSpec &spec, const SyntheticScene &scene,
                                        const std::string &prefix);

/// The spec's background: `default`, `clutter`, or the image file (relative to `spec_dir`).
vpImage<vpRGBa> sequence_background(const SequenceSpec &spec, const std::filesystem::path &spec_dir);

}  // namespace vservo
