#pragma once
// The command-line options that set single detector parameters (`--reference IMG` for the
// texture marker, `--family`, `--tag-id`, ... for AprilTag), shared by `vservo detect` and
// vservo_bench. Each option overrides the YAML parameter of the same name (dashes become
// underscores); a detector without that parameter rejects it with a message naming it.

#include <string>
#include <utility>
#include <vector>

#include "apps/CommandLine.h"
#include "features/ParameterFile.h"

namespace vservo::cli {

/// Option name, value name, help.
inline const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> &detector_parameter_options()
{
  static const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> options{
      {"reference", {"IMG", "texture: the reference artwork (default: visp-images-data Klimt; real sequences: "
                            "../shared/data/markers/Marker3.ppm)"}},
      {"features", {"NAME", "texture: keypoints orb (default), akaze or sift"}},
      {"family", {"NAME", "apriltag: tag family 36h11 (default), 25h9, 16h5, circle21h7, circle49h12, custom48h12, "
                          "standard41h12, standard52h13"}},
      {"tag-id", {"N", "apriltag: the id of the tag whose corners are the reference points (default 0)"}},
      {"tag-size", {"M", "apriltag: side of the tag's black square in metres; enables the pose (default: none)"}},
      {"decimation", {"F", "apriltag: quad decimation factor (default 1)"}},
      {"threads", {"N", "apriltag: detector threads (default 1)"}},
  };
  return options;
}

inline void declare_detector_parameter_options(CommandLine &cl)
{
  for (const auto &[name, text] : detector_parameter_options())
    cl.value(name, text.first, text.second, std::nullopt, true);
}

inline ParameterOverrides detector_parameter_overrides(const CommandLine &cl)
{
  ParameterOverrides overrides;
  for (const auto &option : detector_parameter_options()) {
    if (!cl.has(option.first))
      continue;
    std::string key = option.first;
    for (char &c : key)
      if (c == '-')
        c = '_';
    overrides[key] = cl.text(option.first);
  }
  return overrides;
}

}  // namespace vservo::cli
