// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/LoopChoices.h"

#include <vservo/core/NameTable.h>

namespace vservo::cli {
namespace {

constexpr NameTable<DepthSource, 3> kDepthSourceNames{
    {{DepthSource::fixed, "z"}, {DepthSource::pose, "pose"}, {DepthSource::truth, "true"}}};
constexpr NameTable<PointModel, 2> kPointModelNames{{{PointModel::pose, "pose"}, {PointModel::features, "features"}}};

}  // namespace

std::vector<std::string> depth_source_names() { return kDepthSourceNames.names(); }

DepthSource parse_depth_source(const std::string &name) { return kDepthSourceNames.parse(name, "depth source"); }

std::vector<std::string> point_model_names() { return kPointModelNames.names(); }

PointModel parse_point_model(const std::string &name) { return kPointModelNames.parse(name, "point model"); }

}  // namespace vservo::cli
