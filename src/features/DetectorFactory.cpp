#include "features/DetectorFactory.h"

#include <stdexcept>

#include "features/ColorMarkerDetector.h"

namespace vservo {

std::vector<std::string> detector_names() { return {"color"}; }

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path)
{
  if (name == "color")
    return std::make_unique<ColorMarkerDetector>(config_path.empty() ? ColorMarkerParams{}
                                                                      : load_color_marker_params(config_path));
  std::string valid;
  for (const std::string &n : detector_names())
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + valid);
}

}  // namespace vservo
