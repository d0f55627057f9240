#include "features/DetectorFactory.h"

#include <stdexcept>

#include "features/ColorMarkerDetector.h"
#include "features/TextureMarkerDetector.h"

namespace vservo {

std::vector<std::string> detector_names() { return {"color", "texture"}; }

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path,
                                              const ParameterOverrides &overrides)
{
  if (name == "texture") {
    const TextureMarkerParams params = load_texture_marker_params(config_path, overrides);
    return std::make_unique<TextureMarkerDetector>(
        read_texture_reference(params.reference.empty() ? default_texture_reference() : params.reference), params);
  }
  if (name == "color")
    return std::make_unique<ColorMarkerDetector>(load_color_marker_params(config_path, overrides));
  if (!overrides.empty())
    throw std::invalid_argument("marker '" + name + "' has no parameter '" + overrides.begin()->first + "'");
  std::string valid;
  for (const std::string &n : detector_names())
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + valid);
}

}  // namespace vservo
