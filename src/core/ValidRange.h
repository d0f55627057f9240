// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The valid range of every physical quantity a user gives (option, spec file, motion file,
// CSV), in one place, so that the same quantity has the same rule wherever it appears: the
// marker distance of `vservo sensitivity --values` is checked like that of a synth spec.

#include <string>

namespace vservo {

struct ValidRange {
  double min = 0.0;
  double max = 0.0;
  const char *unit = "";  ///< "s", "m", "px", ... or "" for a plain factor

  bool contains(double value) const { return value >= min && value <= max; }
  /// "0.001..10 s"
  std::string text() const;
};

namespace valid {

// Time.
inline constexpr ValidRange time_step_s{0.001, 10.0, "s"};
inline constexpr ValidRange detection_delay_s{0.0, 10.0, "s"};
inline constexpr ValidRange runtime_ms{0.0, 1e7, "ms"};

// The robot and the servo law.
inline constexpr ValidRange joint_angle_rad{-6.283185307179586, 6.283185307179586, "rad"};  ///< one turn either way
inline constexpr ValidRange jacobian_depth_m{0.01, 100.0, "m"};
inline constexpr ValidRange damping_px_per_rad{0.0, 1e6, "px/rad"};
inline constexpr ValidRange joint_limit_gain{0.0, 100.0, "1/s"};
inline constexpr ValidRange joint_limit_zone{0.0, 0.49, ""};  ///< fraction of the range at each end
inline constexpr ValidRange servo_gain{0.001, 1.0, ""};
inline constexpr ValidRange servo_iterations{1.0, 20.0, ""};
inline constexpr ValidRange lost_error_px{1.0, 1e6, "px"};

// The marker's pose: motion files (world frame) and synthetic views (camera frame).
inline constexpr ValidRange motion_position_m{-100.0, 100.0, "m"};
inline constexpr ValidRange motion_angle_rad{-100.0, 100.0, "rad"};
inline constexpr ValidRange marker_distance_m{0.05, 2.7, "m"};  ///< the background plane is 2.8 m away
inline constexpr ValidRange image_position_px{-2000.0, 3000.0, "px"};
inline constexpr ValidRange roll_deg{-3600.0, 3600.0, "deg"};
inline constexpr ValidRange tilt_deg{-89.0, 89.0, "deg"};

// Imaging conditions.
inline constexpr ValidRange illumination_gain{0.0, 100.0, ""};
inline constexpr ValidRange illumination_gradient{0.0, 10.0, ""};
inline constexpr ValidRange gamma{0.01, 100.0, ""};
inline constexpr ValidRange blur_sigma_px{0.0, 100.0, "px"};
inline constexpr ValidRange motion_blur_px{0.0, 500.0, "px"};
inline constexpr ValidRange noise_sigma{0.0, 255.0, "grey levels"};
inline constexpr ValidRange jpeg_quality{1.0, 100.0, ""};

// Image measurements: points, homographies, tolerances.
inline constexpr ValidRange pixel_coordinate_px{-1e5, 1e5, "px"};
inline constexpr ValidRange homography_entry{-1e9, 1e9, ""};
inline constexpr ValidRange alignment_ecc{-1.0, 1.0, ""};
inline constexpr ValidRange tolerance_px{0.001, 1000.0, "px"};

// A calibrated camera (ViSP's camera XML).
inline constexpr ValidRange focal_length_px{1.0, 1e6, "px"};
inline constexpr ValidRange camera_image_side_px{1.0, 100000.0, "px"};
inline constexpr ValidRange radial_distortion{-10.0, 10.0, ""};  ///< ViSP's kud, kdu

// Counts and seeds.
inline constexpr ValidRange seed{0.0, 2147483647.0, ""};

}  // namespace valid

/// The most time steps one run takes (poses of a motion file, runs of a sweep, views rendered
/// by a sensitivity study): beyond it a request is refused before any work.
constexpr long kMaxWorkItems = 100000;

/// The most time steps of all the runs of one request together (a sweep's runs times the poses
/// of its motions): each part within kMaxWorkItems can still multiply to days of work.
constexpr long kMaxTotalSteps = 10000000;

}  // namespace vservo
