#include "features/DetectorFactory.h"

#include <stdexcept>

#include "features/ColorMarkerDetector.h"
#include "features/LineGridDetector.h"

namespace vservo {

std::vector<std::string> detector_names() { return {"color", "thinline", "thickline"}; }

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path)
{
  if (name == "thinline" || name == "thickline")
    return std::make_unique<LineGridDetector>(name == "thinline" ? thin_line_marker() : thick_line_marker(),
                                              load_line_grid_params(config_path, default_line_grid_params(name)));
  if (name == "color")
    return std::make_unique<ColorMarkerDetector>(config_path.empty() ? ColorMarkerParams{}
                                                                      : load_color_marker_params(config_path));
  std::string valid;
  for (const std::string &n : detector_names())
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + valid);
}

}  // namespace vservo
