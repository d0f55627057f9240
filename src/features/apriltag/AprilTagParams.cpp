// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/apriltag/AprilTagParams.h>

#include <set>
#include <sstream>
#include <stdexcept>

namespace vservo {
namespace {

template <class Params, class Visitor>
void for_each_field(Params &p, Visitor &&visit)
{
  visit("family", p.family);
  visit("tag_id", p.tag_id);
  visit("tag_size", p.tag_size);
  visit("decimation", p.decimation);
  visit("threads", p.threads);
}

const auto kVisitAll = [](auto &params, auto &&visit) { for_each_field(params, visit); };

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument(what);
}

}  // namespace

const char *apriltag_family_names()
{
  return "36h11, 25h9, 16h5, circle21h7, circle49h12, custom48h12, standard41h12, standard52h13";
}

void validate(const AprilTagParams &p)
{
  static const std::set<std::string> families{"36h11",       "25h9",        "16h5",          "circle21h7",
                                              "circle49h12", "custom48h12", "standard41h12", "standard52h13"};
  require(families.count(p.family) == 1,
          "family must be one of " + std::string(apriltag_family_names()) + ", got '" + p.family + "'");
  require(p.tag_id >= 0, "tag_id must be >= 0");
  require(p.tag_size >= 0.0, "tag_size must be >= 0 (0: no pose)");
  require(p.decimation >= 1.0 && p.decimation <= 8.0, "decimation must lie in [1, 8]");
  require(p.threads >= 1 && p.threads <= 64, "threads must be 1..64");
}

AprilTagParams load_apriltag_params(const std::string &path, const ParameterOverrides &overrides)
{
  return load_parameters(AprilTagParams{}, path, "AprilTag config", "apriltag marker", overrides, kVisitAll,
                         [](const AprilTagParams &p) { validate(p); });
}

bool operator==(const AprilTagParams &a, const AprilTagParams &b) { return same_parameters(a, b, kVisitAll); }

}  // namespace vservo
