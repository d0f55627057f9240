// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The command-line options that set single detector parameters (`--reference IMG` for the
// texture marker, `--family`, `--tag-id`, ... for AprilTag), shared by `vservo detect` and
// vservo_bench. Each option overrides the YAML parameter of the same name (dashes become
// underscores); a detector without that parameter rejects it with a message naming it.
// Numeric options are checked here, as every command checks its numbers, so that a bad value
// is a usage error naming the option.

#include <optional>
#include <string>
#include <vector>

#include <vservo/core/ParameterFile.h>
#include <vservo/io/CommandLine.h>

namespace vservo::cli {

struct DetectorParameterOption {
  std::string name;
  std::string value_name;
  std::string help;
  enum class Kind { text, whole, number } kind = Kind::text;
  std::optional<ValidRange> range;
};

inline const std::vector<DetectorParameterOption> &detector_parameter_options()
{
  using Kind = DetectorParameterOption::Kind;
  static const std::vector<DetectorParameterOption> options{
      {"reference", "IMG",
       "texture: the reference artwork (default: visp-images-data Klimt; real sequences: "
       "../shared/data/markers/Marker3.ppm)",
       Kind::text, std::nullopt},
      {"features", "NAME", "texture: keypoints orb (default), akaze or sift", Kind::text, std::nullopt},
      {"family", "NAME",
       "apriltag: tag family 36h11 (default), 25h9, 16h5, circle21h7, circle49h12, custom48h12, standard41h12, "
       "standard52h13",
       Kind::text, std::nullopt},
      {"tag-id", "N", "apriltag: the id of the tag whose corners are the reference points (default 0)", Kind::whole,
       ValidRange{0, 100000, ""}},
      {"tag-size", "M", "apriltag: side of the tag's black square in metres; enables the pose (default: none)",
       Kind::number, ValidRange{0.001, 10, "m"}},
      {"decimation", "F", "apriltag: quad decimation factor (default 1)", Kind::number, ValidRange{1, 8, ""}},
      {"threads", "N", "apriltag: detector threads (default 1)", Kind::whole, ValidRange{1, 64, ""}},
  };
  return options;
}

inline void declare_detector_parameter_options(CommandLine &cl)
{
  for (const DetectorParameterOption &option : detector_parameter_options()) {
    cl.value(option.name, option.value_name, option.help, std::nullopt, true);
    if (option.range)
      cl.within(*option.range);
  }
}

/// The options given, as parameter overrides; a numeric one that is not a number in its range
/// is a UsageError naming it.
inline ParameterOverrides detector_parameter_overrides(const CommandLine &cl)
{
  using Kind = DetectorParameterOption::Kind;
  ParameterOverrides overrides;
  for (const DetectorParameterOption &option : detector_parameter_options()) {
    if (!cl.has(option.name))
      continue;
    if (option.kind == Kind::whole)
      cl.integer(option.name);
    else if (option.kind == Kind::number)
      cl.number(option.name);
    std::string key = option.name;
    for (char &c : key)
      if (c == '-')
        c = '_';
    overrides[key] = cl.text(option.name);
  }
  return overrides;
}

}  // namespace vservo::cli
