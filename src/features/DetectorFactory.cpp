#include "features/DetectorFactory.h"

#include <stdexcept>

namespace vservo {

std::vector<std::string> detector_names() { return {}; }

std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path)
{
  (void)config_path;
  std::string valid;
  for (const std::string &n : detector_names())
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + valid);
}

}  // namespace vservo
