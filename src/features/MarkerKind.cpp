// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerKind.h>

#include <vservo/core/NameTable.h>

namespace vservo {
namespace {

constexpr NameTable<MarkerKind, 5> kMarkerKindNames{{{MarkerKind::color, "color"},
                                                     {MarkerKind::thinline, "thinline"},
                                                     {MarkerKind::thickline, "thickline"},
                                                     {MarkerKind::texture, "texture"},
                                                     {MarkerKind::apriltag, "apriltag"}}};

}  // namespace

std::vector<std::string> marker_kind_names() { return kMarkerKindNames.names(); }

MarkerKind parse_marker_kind(const std::string &name) { return kMarkerKindNames.parse(name, "marker", "valid markers"); }

std::string marker_kind_name(MarkerKind kind) { return kMarkerKindNames.name_of(kind); }

}  // namespace vservo
