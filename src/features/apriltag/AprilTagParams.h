// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Parameters of the AprilTag detector (the fiducial baseline). data/config/apriltag.yml
// lists the defaults.

#include <string>

#include <vservo/core/ParameterFile.h>

namespace vservo {

struct AprilTagParams {
  /// Tag family: 36h11 (default), 25h9, 16h5, circle21h7, circle49h12, custom48h12,
  /// standard41h12, standard52h13.
  std::string family = "36h11";
  /// The tag whose corners and centre are the reference points; other tags are ignored.
  int tag_id = 0;
  /// Side of the tag's black square in metres (ViSP's convention). 0: no pose.
  double tag_size = 0.0;
  /// Quad detection on an image decimated by this factor (1: full resolution; 2 searches a
  /// quarter of the pixels, the corners are still refined at full resolution).
  double decimation = 1.0;
  /// Detector threads (the benchmark figures use 1).
  int threads = 1;
};

/// Reads a cv::FileStorage YAML file (empty path: defaults), then applies `overrides`.
/// Throws std::runtime_error naming the file and the key.
AprilTagParams load_apriltag_params(const std::string &path, const ParameterOverrides &overrides = {});

/// Field-by-field equality (used to check that the shipped YAML matches the defaults).
bool operator==(const AprilTagParams &a, const AprilTagParams &b);

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const AprilTagParams &params);

/// The valid values of `family`, in the order above.
const char *apriltag_family_names();

}  // namespace vservo
