// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// targets.csv of `vservo servo` and `vservo track`: the desired features in pixels, as the
// first frame gave them, beside the exact projections of the same points through the
// camera's intrinsics (the two are the same for the tracking experiment, which uses exact
// projections; the servo's desired features are detections).

#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/io/OutputFiles.h>

namespace vservo {

/// point,u_px,v_px,exact_u_px,exact_v_px: one row per point, `names`, `desired` and `exact`
/// in the same order; `exact` empty (a camera's frames have no truth) leaves the exact cells empty.
void write_targets(std::ostream &out, const std::vector<std::string> &names, const std::vector<cv::Point2d> &desired,
                   const std::vector<cv::Point2d> &exact);

OutputKind targets_output_kind();

}  // namespace vservo
