#include <vservo/features/MarkerKind.h>

#include <stdexcept>

namespace vservo {

std::vector<std::string> marker_kind_names() { return {"color", "thinline", "thickline", "texture", "apriltag"}; }

MarkerKind parse_marker_kind(const std::string &name)
{
  const std::vector<std::string> names = marker_kind_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name)
      return static_cast<MarkerKind>(i);
  std::string valid;
  for (const std::string &n : names)
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown marker '" + name + "'; valid markers: " + valid);
}

std::string marker_kind_name(MarkerKind kind) { return marker_kind_names().at(static_cast<std::size_t>(kind)); }

}  // namespace vservo
