#include <vservo/features/DetectorFactory.h>

#include <stdexcept>

#include <vservo/core/TextList.h>
#include <vservo/features/apriltag/AprilTagMarkerDetector.h>
#include <vservo/features/color/ColorMarkerDetector.h>
#include <vservo/features/linegrid/LineGridDetector.h>
#include <vservo/features/texture/TextureMarkerDetector.h>

namespace vservo {

std::vector<std::string> detector_names() { return {"color", "texture", "apriltag", "thinline", "thickline"}; }

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path,
                                              const ParameterOverrides &overrides)
{
  if (name == "texture") {
    const TextureMarkerParams params = load_texture_marker_params(config_path, overrides);
    return std::make_unique<TextureMarkerDetector>(
        read_texture_reference(params.reference.empty() ? default_texture_reference() : params.reference), params);
  }
  if (name == "thinline" || name == "thickline")
    return std::make_unique<LineGridDetector>(name == "thinline" ? thin_line_marker() : thick_line_marker(),
                                              load_line_grid_params(config_path, default_line_grid_params(name), overrides));
  if (name == "color")
    return std::make_unique<ColorMarkerDetector>(load_color_marker_params(config_path, overrides));
  if (name == "apriltag")
    return std::make_unique<AprilTagMarkerDetector>(load_apriltag_params(config_path, overrides));
  if (!overrides.empty())
    throw std::invalid_argument("marker '" + name + "' has no parameter '" + overrides.begin()->first + "'");
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + join_list(detector_names()));
}

}  // namespace vservo
