// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorMarkerParams.h>

#include <stdexcept>
#include <vector>

#include <vservo/core/ParameterFile.h>

namespace vservo {
namespace {

// One list of (name, field) pairs serves reading (ParameterFile.h) and comparison, so a new
// parameter is one line here.
template <class Params, class Visitor>
void for_each_field(Params &p, Visitor &&visit)
{
  visit("scan_step", p.scan_step);
  visit("red_over_green", p.red_over_green);
  visit("red_over_blue", p.red_over_blue);
  visit("blue_over_green", p.blue_over_green);
  visit("blue_over_red", p.blue_over_red);
  visit("plate_green_over_red", p.plate_green_over_red);
  visit("plate_green_over_blue", p.plate_green_over_blue);
  visit("min_level", p.min_level);
  visit("min_disc_area", p.min_disc_area);
  visit("max_disc_area", p.max_disc_area);
  visit("min_axis_ratio", p.min_axis_ratio);
  visit("min_fill", p.min_fill);
  visit("max_fill", p.max_fill);
  visit("ring_scale", p.ring_scale);
  visit("min_ring_plate_fraction", p.min_ring_plate_fraction);
  visit("max_area_ratio", p.max_area_ratio);
  visit("min_spacing_ratio", p.min_spacing_ratio);
  visit("max_spacing_ratio", p.max_spacing_ratio);
  visit("min_contrast", p.min_contrast);
  visit("area_tolerance", p.area_tolerance);
  visit("max_area_spread", p.max_area_spread);
  visit("perspective_correction", p.perspective_correction);
}

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument(what);
}

const auto kVisitAll = [](auto &params, auto &&visit) { for_each_field(params, visit); };

}  // namespace

void validate(const ColorMarkerParams &p)
{
  require(p.scan_step >= 1 && p.scan_step <= 16, "scan_step must be 1..16");
  for (const double ratio : {p.red_over_green, p.red_over_blue, p.blue_over_green, p.blue_over_red,
                             p.plate_green_over_red, p.plate_green_over_blue})
    require(ratio >= 0.5 && ratio <= 10.0, "colour ratios must lie in 0.5..10");
  require(p.min_level >= 0 && p.min_level < 255, "min_level must be 0..254");
  require(p.min_disc_area >= 4.0 && p.min_disc_area < p.max_disc_area,
          "min_disc_area must be >= 4 and below max_disc_area");
  require(p.min_axis_ratio > 0.0 && p.min_axis_ratio <= 1.0, "min_axis_ratio must lie in (0, 1]");
  require(p.min_fill > 0.0 && p.min_fill <= 1.0 && p.max_fill >= 1.0, "need 0 < min_fill <= 1 <= max_fill");
  require(p.ring_scale > 1.05 && p.ring_scale < 1.95, "ring_scale must lie in (1.05, 1.95): between disc and next disc");
  require(p.min_ring_plate_fraction > 0.0 && p.min_ring_plate_fraction <= 1.0,
          "min_ring_plate_fraction must lie in (0, 1]");
  require(p.max_area_ratio >= 1.0, "max_area_ratio must be >= 1");
  require(p.min_spacing_ratio > 0.0 && p.min_spacing_ratio < p.max_spacing_ratio,
          "need 0 < min_spacing_ratio < max_spacing_ratio");
  require(p.min_contrast > 0.0, "min_contrast must be > 0");
  require(p.area_tolerance > 0.0 && p.area_tolerance < 1.0, "area_tolerance must lie in (0, 1)");
  require(p.max_area_spread >= 1.0, "max_area_spread must be >= 1");
}

ColorMarkerParams load_color_marker_params(const std::string &path, const ParameterOverrides &overrides)
{
  return load_parameters(ColorMarkerParams{}, path, "colour-marker config", "colour marker", overrides, kVisitAll,
                         [](const ColorMarkerParams &p) { validate(p); });
}

bool operator==(const ColorMarkerParams &a, const ColorMarkerParams &b) { return same_parameters(a, b, kVisitAll); }

}  // namespace vservo
