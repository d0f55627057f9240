// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/LineGridParams.h>

#include <stdexcept>
#include <vector>

#include <vservo/core/ParameterFile.h>

namespace vservo {
namespace {

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument(what);
}

template <class Params, class Visitor>
void for_each_field(Params &p, Visitor &&visit)
{
  visit("search_level", p.search_level);
  visit("blackhat_kernel", p.blackhat_kernel);
  visit("wide_search_level", p.wide_search_level);
  visit("wide_blackhat_kernel", p.wide_blackhat_kernel);
  visit("blackhat_threshold", p.blackhat_threshold);
  visit("min_line_length", p.min_line_length);
  visit("max_line_gap", p.max_line_gap);
  visit("max_lines", p.max_lines);
  visit("max_wide_lines", p.max_wide_lines);
  visit("min_crossing_angle_deg", p.min_crossing_angle_deg);
  visit("min_side", p.min_side);
  visit("verify_window", p.verify_window);
  visit("min_stripe_contrast", p.min_stripe_contrast);
  visit("max_unexpected_dark_run", p.max_unexpected_dark_run);
  visit("edge_search", p.edge_search);
  visit("final_edge_search", p.final_edge_search);
  visit("edge_search_width_share", p.edge_search_width_share);
  visit("profile_spacing", p.profile_spacing);
  visit("max_profiles", p.max_profiles);
  visit("min_edge_gradient", p.min_edge_gradient);
  visit("min_profile_fraction", p.min_profile_fraction);
  visit("max_refinement_shift", p.max_refinement_shift);
  visit("blur_blackhat_kernel", p.blur_blackhat_kernel);
  visit("blur_blackhat_threshold", p.blur_blackhat_threshold);
  visit("blur_min_stripe_contrast", p.blur_min_stripe_contrast);
  visit("max_blur_px", p.max_blur_px);
  visit("min_ink_fraction", p.min_ink_fraction);
  visit("max_ink_fraction", p.max_ink_fraction);
  visit("max_model_residual", p.max_model_residual);
  visit("max_hidden_corner_gap", p.max_hidden_corner_gap);
  visit("max_occluded_share", p.max_occluded_share);
  visit("robust_min_line_length", p.robust_min_line_length);
}

const auto kVisitAll = [](auto &params, auto &&visit) { for_each_field(params, visit); };

}  // namespace

LineGridParams default_line_grid_params(const std::string &marker_name)
{
  LineGridParams params;
  if (marker_name == "thickline") {
    // The bar is 35.5 artwork px wide: 24..65 px in the real frames, 3..8 px at level 3.
    params.wide_search_level = 3;
    params.wide_blackhat_kernel = 11;
    return params;
  }
  if (marker_name != "thinline")
    throw std::invalid_argument("no line-grid defaults for marker '" + marker_name + "' (thinline, thickline)");
  return params;
}

void validate(const LineGridParams &p)
{
  require(p.search_level >= 0 && p.search_level <= 4, "search_level must be 0..4");
  require(p.blackhat_kernel >= 3 && p.blackhat_kernel <= 63 && p.blackhat_kernel % 2 == 1,
          "blackhat_kernel must be odd, 3..63");
  require(p.wide_search_level >= 0 && p.wide_search_level <= 5, "wide_search_level must be 0..5 (0: off)");
  require(p.wide_blackhat_kernel >= 3 && p.wide_blackhat_kernel <= 63 && p.wide_blackhat_kernel % 2 == 1,
          "wide_blackhat_kernel must be odd, 3..63");
  require(p.blackhat_threshold > 0.0 && p.blackhat_threshold < 255.0, "blackhat_threshold must lie in (0, 255)");
  require(p.min_line_length >= 8.0, "min_line_length must be >= 8");
  require(p.max_line_gap >= 0.0, "max_line_gap must be >= 0");
  require(p.max_lines >= 4 && p.max_lines <= 200, "max_lines must be 4..200");
  require(p.max_wide_lines >= 1 && p.max_wide_lines <= 200, "max_wide_lines must be 1..200");
  require(p.min_crossing_angle_deg > 0.0 && p.min_crossing_angle_deg < 90.0,
          "min_crossing_angle_deg must lie in (0, 90)");
  require(p.min_side > 0.0, "min_side must be > 0");
  require(p.verify_window >= 0.0, "verify_window must be >= 0");
  require(p.min_stripe_contrast > 0.0 && p.min_stripe_contrast < 1.0, "min_stripe_contrast must lie in (0, 1)");
  require(p.max_unexpected_dark_run > 0.0, "max_unexpected_dark_run must be > 0");
  require(p.edge_search > 0.0 && p.final_edge_search > 0.0, "edge_search and final_edge_search must be > 0");
  require(p.edge_search_width_share >= 0.0 && p.edge_search_width_share <= 1.0,
          "edge_search_width_share must lie in [0, 1]");
  require(p.profile_spacing >= 0.25, "profile_spacing must be >= 0.25");
  require(p.max_profiles >= 4, "max_profiles must be >= 4");
  require(p.min_edge_gradient > 0.0, "min_edge_gradient must be > 0");
  require(p.min_profile_fraction > 0.0 && p.min_profile_fraction <= 1.0, "min_profile_fraction must lie in (0, 1]");
  require(p.max_refinement_shift > 0.0, "max_refinement_shift must be > 0");
  require(p.blur_blackhat_kernel >= 3 && p.blur_blackhat_kernel <= 63 && p.blur_blackhat_kernel % 2 == 1,
          "blur_blackhat_kernel must be odd, 3..63");
  require(p.blur_blackhat_threshold > 0.0 && p.blur_blackhat_threshold < 255.0,
          "blur_blackhat_threshold must lie in (0, 255)");
  require(p.blur_min_stripe_contrast > 0.0 && p.blur_min_stripe_contrast < 1.0,
          "blur_min_stripe_contrast must lie in (0, 1)");
  require(p.max_blur_px >= 0.0, "max_blur_px must be >= 0");
  require(p.min_ink_fraction > 0.0 && p.min_ink_fraction < p.max_ink_fraction,
          "min_ink_fraction must be > 0 and below max_ink_fraction");
  require(p.max_model_residual > 0.0, "max_model_residual must be > 0");
  require(p.max_hidden_corner_gap >= 0.0, "max_hidden_corner_gap must be >= 0");
  require(p.max_occluded_share >= 0.0 && p.max_occluded_share < 1.0, "max_occluded_share must lie in [0, 1)");
  require(p.robust_min_line_length >= 8.0, "robust_min_line_length must be >= 8");
}

LineGridParams load_line_grid_params(const std::string &path, const LineGridParams &defaults,
                                     const ParameterOverrides &overrides)
{
  return load_parameters(defaults, path, "line-grid config", "line-grid marker", overrides, kVisitAll,
                         [](const LineGridParams &p) { validate(p); });
}

bool operator==(const LineGridParams &a, const LineGridParams &b) { return same_parameters(a, b, kVisitAll); }

}  // namespace vservo
