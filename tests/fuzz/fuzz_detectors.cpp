// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz target: every registered detector, on an image made from the input bytes (raw pixels
// or a marker under stress, FuzzImage.h), either reports "not found" with a reason or four
// finite points, each inside the image exactly when its `inside` flag says so.

#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "FuzzImage.h"
#include "FuzzTarget.h"
#include <vservo/features/DetectorFactory.h>

namespace {

bool finite(const vpImagePoint &p) { return std::isfinite(p.get_u()) && std::isfinite(p.get_v()); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  static std::vector<std::unique_ptr<vservo::MarkerDetector>> detectors = [] {
    std::vector<std::unique_ptr<vservo::MarkerDetector>> all;
    for (const std::string &name : vservo::marker_kind_names())
      all.push_back(vservo::make_detector(name));
    return all;
  }();
  const cv::Mat image = vservo::fuzz::image_from(data, size);
  for (const auto &detector : detectors) {
    const vservo::MarkerDetection result = detector->detect(image);
    if (!result.found) {
      VSERVO_FUZZ_CHECK(result.points.empty());
      VSERVO_FUZZ_CHECK(!result.reason.empty());
      continue;
    }
    VSERVO_FUZZ_CHECK(result.points.size() == 4);
    for (std::size_t k = 0; k < result.points.size(); ++k) {
      VSERVO_FUZZ_CHECK(finite(result.points[k]));
      VSERVO_FUZZ_CHECK(result.inside[k] ==
                        vservo::in_image({result.points[k].get_u(), result.points[k].get_v()}, image.size()));
    }
    VSERVO_FUZZ_CHECK(finite(result.center));
  }
  return 0;
}
