// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The sensitivity study: one factor at a time varied from the nominal view (marker 0.5 m
// ahead, fronto-parallel, centred, no degradation), several jittered samples per setting,
// each rendered with its exact ground truth and given to a detector.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vservo/features/MarkerDetector.h>
#include <vservo/core/ValidRange.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {

/// One factor: its name (with its unit: distance_m, tilt_x_deg, ...), the nominal value and
/// the values swept, in sweep order (the nominal among them).
struct SensitivityFactor {
  std::string name;
  double nominal = 0.0;
  std::vector<double> values;
  /// For position_u / position_v: the other coordinate's grid; each value is then sampled
  /// once at every grid point of the other coordinate instead of `samples` times.
  std::vector<double> cross_grid;
  /// The values the factor may take: the same range as the quantity in a sequence spec.
  ValidRange range;
};

/// position_u, position_v, roll_deg, tilt_x_deg, tilt_y_deg, distance_m, gain, gamma,
/// gradient, blur_sigma_px, motion_blur_px, noise_sigma, jpeg_quality.
std::vector<SensitivityFactor> sensitivity_factors();

/// The factor called `name`; throws std::invalid_argument listing the names.
SensitivityFactor sensitivity_factor(const std::string &name);

/// What one sample renders.
struct SensitivitySample {
  MarkerView view;
  SyntheticConditions conditions;
};

/// The samples of `factor` at `value`: the nominal view with the factor set to `value`, a
/// small random pose jitter (centre +-4 px, distance +-1 %, roll and tilts +-2 deg; the
/// factor itself is set exactly) and random
/// noise seed, blur and gradient directions, from a generator seeded by `seed`, the factor,
/// the value's index and the sample's index.
std::vector<SensitivitySample> sensitivity_samples(const SensitivityFactor &factor, std::size_t value_index,
                                                   int samples, std::uint64_t seed);

/// One line of sensitivity.csv. The figures are over the samples whose reference points are
/// all in view (`samples`); the others are neither rendered nor counted.
struct SensitivityRow {
  std::string marker;
  std::string factor;
  double value = 0.0;
  std::size_t samples = 0;
  double success_rate = 0.0;           ///< found with every point within the tolerance
  std::optional<double> median_err_px;  ///< over the points of found samples
  std::optional<double> p95_err_px;
  std::optional<double> median_ms;      ///< detection time, full-frame mode
};

struct SensitivityOptions {
  int samples = 5;
  std::uint64_t seed = 1;
  double tolerance_px = 5.0;
  std::vector<SensitivityFactor> factors = sensitivity_factors();
};

/// Called after each setting with the row just measured.
using SensitivityProgress = std::function<void(const SensitivityRow &)>;

/// Runs every setting of every factor for one marker.
std::vector<SensitivityRow> run_sensitivity(SyntheticScene &scene, MarkerDetector &detector, const std::string &marker,
                                            const SensitivityOptions &options,
                                            const SensitivityProgress &progress = {});

}  // namespace vservo
