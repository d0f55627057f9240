// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/DetectorFactory.h>

#include <stdexcept>

#include <vservo/features/MarkerKind.h>
#include <vservo/features/apriltag/AprilTagMarkerDetector.h>
#include <vservo/features/color/ColorMarkerDetector.h>
#include <vservo/features/linegrid/LineGridDetector.h>
#include <vservo/features/texture/TextureMarkerDetector.h>

namespace vservo {

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path,
                                              const ParameterOverrides &overrides)
{
  switch (parse_marker_kind(name)) {
  case MarkerKind::texture: {
    const TextureMarkerParams params = load_texture_marker_params(config_path, overrides);
    return std::make_unique<TextureMarkerDetector>(
        read_texture_reference(params.reference.empty() ? default_texture_reference() : params.reference), params);
  }
  case MarkerKind::thinline:
  case MarkerKind::thickline:
    return std::make_unique<LineGridDetector>(name == "thinline" ? thin_line_marker() : thick_line_marker(),
                                              load_line_grid_params(config_path, default_line_grid_params(name), overrides));
  case MarkerKind::color:
    return std::make_unique<ColorMarkerDetector>(load_color_marker_params(config_path, overrides));
  case MarkerKind::apriltag:
    return std::make_unique<AprilTagMarkerDetector>(load_apriltag_params(config_path, overrides));
  }
  throw std::logic_error("unhandled marker kind");
}

}  // namespace vservo
