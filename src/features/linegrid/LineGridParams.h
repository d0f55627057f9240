// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Parameters of the line-grid detector (markers 2a "thinline" and 2b "thickline"). The
// compiled-in defaults serve every real sequence; data/config/thinline.yml and thickline.yml
// list them. Lengths are in full-resolution pixels unless the name says otherwise.

#include <string>

#include <vservo/core/ParameterFile.h>

namespace vservo {

struct LineGridParams {
  /// The coarse search for thin stripes runs on the frame downsampled 2^search_level times
  /// (2 x 2 averages). 2 (256 x 192 for a 1024 x 768 frame) keeps the 1.4 px thin lines of the
  /// most oblique real frames at about a third of their contrast, well above the threshold.
  int search_level = 2;
  /// Black-hat (closing minus image) kernel side in search pixels: it must exceed the widest
  /// thin stripe there (<= 3 px); the smaller it is, the less dark background clutter passes.
  int blackhat_kernel = 5;
  /// Wide stripes (the thick bar) are searched at this level with this kernel as well; 0 turns
  /// that search off. At level 3 the real frames' bar is 3..8 px wide.
  int wide_search_level = 0;
  int wide_blackhat_kernel = 11;
  /// Black-hat level (grey levels) that marks a search pixel as "dark stripe".
  double blackhat_threshold = 14.0;
  /// Shortest stripe (the marker's lines are >= 170 px long in the real frames).
  double min_line_length = 96.0;
  /// Longest interruption of a stripe's support (blur, glare).
  double max_line_gap = 16.0;
  /// At most this many thin and wide stripe candidates (the longest) enter the hypotheses.
  int max_lines = 32;
  int max_wide_lines = 16;
  /// Smallest angle between the two line families in the image (perspective shrinks the 90 deg).
  double min_crossing_angle_deg = 20.0;
  /// Smallest side of the reference rectangle in the image.
  double min_side = 40.0;

  /// Appearance test: how far (image px) a stripe may lie from where the coarse homography
  /// puts it; its darkest sample in that window counts.
  double verify_window = 3.0;
  /// Each stripe's darkness relative to the plate on both sides of it: (plate - stripe) / plate.
  double min_stripe_contrast = 0.25;
  /// Inside the reference rectangle, away from the stripes, no dark run longer than this
  /// (image px) may occur: this rejects plain grids whose extra lines the marker lacks.
  double max_unexpected_dark_run = 1.5;

  /// Sub-pixel refinement: the first pass searches each stripe edge this far (image px) from
  /// its predicted position, the second pass `final_edge_search` around the first result.
  double edge_search = 4.0;
  double final_edge_search = 1.5;
  /// The first pass adds this fraction of the stripe's predicted width to edge_search: the coarse
  /// centre of a wide bar is less certain than a thin line's.
  double edge_search_width_share = 0.25;
  /// Spacing of the edge profiles along a line (image px), widened where a line would get more
  /// than max_profiles: a large view then costs no more than a 300 px one, and the fit of that
  /// many profiles is already far below a tenth of a pixel.
  double profile_spacing = 2.0;
  int max_profiles = 64;
  /// Weakest accepted edge (grey levels per pixel of the profile's derivative).
  double min_edge_gradient = 4.0;
  /// A line fit needs at least this fraction of its profiles to find both edges.
  double min_profile_fraction = 0.4;
  /// The refined corners may move at most this far (image px) from the coarse ones.
  double max_refinement_shift = 16.0;

  /// The robust pass, tried when the sharp one above finds nothing: motion blur and defocus
  /// spread a thin line's darkness over many pixels and lower its peak, so the coarse search's
  /// black-hat is wider (kernel in search pixels) with a lower threshold and a lower contrast for
  /// the trimmed support; the appearance test and the refinement read each stripe's ink (the
  /// integral of its darkness across it, which blur keeps) and its centroid instead of its peak
  /// and edges (StripeInk.h).
  int blur_blackhat_kernel = 9;
  double blur_blackhat_threshold = 6.0;
  double blur_min_stripe_contrast = 0.04;
  /// How far (image px) beyond its edges a stripe's ink may have spread: half a motion path of
  /// 20 px, or 2.5 Gaussian sigmas of 4 px, plus room.
  double max_blur_px = 12.0;
  /// A stripe's ink width against its predicted width, median over its places: at least the
  /// first (it is there, whatever the blur), at most the second (no wide dark band).
  double min_ink_fraction = 0.3;
  double max_ink_fraction = 2.0;
  /// The robust pass's result is checked against the model: every stripe other than the four
  /// reference ones, refined on its own, must lie within this distance (image px, at both ends
  /// of its reference span) of where the reference stripes' homography puts it.
  double max_model_residual = 1.0;
  /// Occluders, in the same pass: a quadrilateral's corner may lie this far (image px) beyond
  /// its candidates' support, and at most this share of each stripe's places may be unreadable
  /// or show another grey than the plate's (an occluder over the stripe).
  double max_hidden_corner_gap = 80.0;
  double max_occluded_share = 0.5;
  /// A far plate, in the same pass: the coarse search keeps stripes this long (image px; a
  /// 1.6 m plate's lines are about 100 px long, less once trimmed).
  double robust_min_line_length = 48.0;
};

/// The defaults for a marker by its detector name: "thinline" or "thickline" (which needs a
/// black-hat kernel wider than its bar). Throws std::invalid_argument for another name.
LineGridParams default_line_grid_params(const std::string &marker_name);

/// `defaults`, then the keys of the YAML file `path` (cv::FileStorage; empty: none), then
/// `overrides`. An unknown key, a value of the wrong type or out of range throws
/// std::runtime_error naming the file and the key.
LineGridParams load_line_grid_params(const std::string &path, const LineGridParams &defaults,
                                     const ParameterOverrides &overrides = {});

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const LineGridParams &params);

bool operator==(const LineGridParams &a, const LineGridParams &b);

}  // namespace vservo
