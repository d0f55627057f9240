// Fuzz target: every registered detector, on an image made from the input bytes, either
// reports "not found" or points that are finite and inside the image.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "FuzzTarget.h"
#include "features/DetectorFactory.h"

namespace {

// Layout of an input: width byte, height byte, channel byte, then pixel bytes repeated
// over the image. Small images keep every detector fast enough for many runs a second.
cv::Mat image_from(const std::uint8_t *data, std::size_t size)
{
  const int width = 1 + (size > 0 ? data[0] : 0) % 256;
  const int height = 1 + (size > 1 ? data[1] : 0) % 192;
  const bool colour = size > 2 ? (data[2] & 1) != 0 : true;
  cv::Mat image(height, width, colour ? CV_8UC3 : CV_8UC1);
  const std::size_t header = std::min<std::size_t>(size, 3);
  const std::size_t payload = size - header;
  const std::size_t total = image.total() * image.elemSize();
  for (std::size_t i = 0; i < total; ++i)
    image.data[i] = payload ? data[header + i % payload] : 0;
  return image;
}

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
    for (const std::string &name : vservo::detector_names())
      all.push_back(vservo::make_detector(name));
    return all;
  }();
  const cv::Mat image = image_from(data, size);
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
