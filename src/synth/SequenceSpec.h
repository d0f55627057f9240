// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The spec of a synthetic sequence (data/sequences/*.yml): frame count, seed, the ranges
// the marker's view and the imaging conditions move through, occlusion and out-of-view
// frames, and the background. A plain struct whose defaults are the nominal view without
// any degradation; read from an OpenCV YAML file (cv::FileStorage, `%YAML:1.0` first line).
//
// A range is written `key: [min, max]`; a single number means min = max. Every key is
// optional. See data/sequences/README.md for the format with an example.

#include <cstdint>
#include <filesystem>
#include <string>

namespace vservo {

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

struct SequenceSpec {
  std::string description;
  int frames = 40;             ///< 1..10000
  std::uint64_t seed = 1;      ///< everything random in the sequence derives from it
  /// How many slow back-and-forth swings each ranged value makes over the sequence.
  double cycles = 1.5;
  /// `default` (the project's smooth background), `clutter` (the project's cluttered one) or
  /// an image file (relative paths are relative to the spec file).
  std::string background = "default";

  // The marker's view (see MarkerView).
  ValueRange u_px{512, 512};
  ValueRange v_px{384, 384};
  ValueRange distance_m{0.5, 0.5};
  ValueRange roll_deg{0, 0};
  ValueRange tilt_x_deg{0, 0};
  ValueRange tilt_y_deg{0, 0};

  // Imaging conditions (see SyntheticConditions).
  ValueRange gain{1, 1};
  ValueRange gradient{0, 0};
  ValueRange gamma{1, 1};
  ValueRange blur_sigma_px{0, 0};
  ValueRange motion_blur_px{0, 0};
  ValueRange noise_sigma{0, 0};
  ValueRange jpeg_quality{0, 0};  ///< 0 = no JPEG compression, else 1..100

  /// Fraction of frames with an occluding object over the marker, and its side as a
  /// fraction of the marker's size in the image.
  double occlusion_probability = 0.0;
  ValueRange occlusion_size{0.15, 0.35};
  /// Fraction of frames whose marker centre is moved onto an image border, so that part of
  /// the marker (and of its reference points) is outside the image.
  double out_of_view_probability = 0.0;
};

/// Reads and checks a spec. Throws std::runtime_error "FILE:LINE: key 'k': expected ..., got
/// ..." for an unreadable file, an unknown key or a value out of its domain (io/ValidRange.h:
/// the same ranges as every other input of the same quantity).
SequenceSpec load_sequence_spec(const std::filesystem::path &path);

/// Checks the values' domains; throws YamlKeyError (a std::invalid_argument) naming the key.
void validate_sequence_spec(const SequenceSpec &spec);

}  // namespace vservo
