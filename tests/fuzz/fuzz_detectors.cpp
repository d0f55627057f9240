// Fuzz target: every registered detector, on an image made from the input bytes (raw pixels
// or a marker under stress, FuzzImage.h), either reports "not found" or points that are
// finite and inside the image.

#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "FuzzImage.h"
#include "FuzzTarget.h"
#include <vservo/features/DetectorFactory.h>

namespace {

bool inside(const vpImagePoint &p, const cv::Mat &image)
{
  return std::isfinite(p.get_u()) && std::isfinite(p.get_v()) && p.get_u() >= -0.5 && p.get_v() >= -0.5 &&
         p.get_u() <= image.cols - 0.5 && p.get_v() <= image.rows - 0.5;
}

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
      continue;
    }
    VSERVO_FUZZ_CHECK(!result.points.empty());
    for (const vpImagePoint &p : result.points)
      VSERVO_FUZZ_CHECK(inside(p, image));
    VSERVO_FUZZ_CHECK(inside(result.center, image));
  }
  return 0;
}
