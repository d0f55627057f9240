// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The image a detector fuzz input stands for, shared by the fuzz target (fuzz_detectors.cpp)
// and the test that checks its corpus (tests/features/test_MarkerDetector.cpp). Random bytes
// alone never make a findable marker, so half of the inputs describe one: a marker's artwork
// seen through a camera, then stressed (cut by the image border, tiny, steeply tilted,
// occluded, noisy) by what the bytes say.
//
// Layout: byte 0 picks the kind of input.
//  even, raw pixels: width, height, channels (bit 0: colour), then pixel bytes repeated over the image;
//  odd, a marker: marker (index into marker_kind_names(); bit 3: grey image), width, height,
//    scale, roll, tilt x, tilt y, centre x, centre y, noise, background, occluder x, y, width,
//    height, then (x, y, value) triplets that overwrite single pixels.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

#include <vservo/sim/MarkerTextures.h>

namespace vservo::fuzz {

/// Byte `k` of the input, 0 past its end.
inline std::uint8_t byte_at(const std::uint8_t *data, std::size_t size, std::size_t k) { return k < size ? data[k] : 0; }

inline cv::Mat raw_image(const std::uint8_t *data, std::size_t size)
{
  const int width = 1 + byte_at(data, size, 0) % 256;
  const int height = 1 + byte_at(data, size, 1) % 192;
  const bool colour = size > 2 ? (data[2] & 1) != 0 : true;
  cv::Mat image(height, width, colour ? CV_8UC3 : CV_8UC1);
  const std::size_t header = std::min<std::size_t>(size, 3);
  const std::size_t payload = size - header;
  const std::size_t total = image.total() * image.elemSize();
  for (std::size_t i = 0; i < total; ++i)
    image.data[i] = payload ? data[header + i % payload] : 0;
  return image;
}

/// The artwork of every marker kind in BGR, in the order of marker_kind_names(), made once.
inline const cv::Mat &artwork_bgr(std::size_t kind)
{
  static const std::array<cv::Mat, 5> artworks = [] {
    std::array<cv::Mat, 5> bgr;
    const std::vector<std::string> names = marker_kind_names();
    for (std::size_t k = 0; k < bgr.size(); ++k)
      vpImageConvert::convert(make_marker_artwork(parse_marker_kind(names.at(k))).image, bgr[k]);
    return bgr;
  }();
  return artworks.at(kind % artworks.size());
}

/// The artwork -> image homography of a plate `scale` times the artwork's size when seen
/// face-on, turned by `roll_deg` in its plane, tilted by `tilt_x_deg` and `tilt_y_deg`,
/// its centre at `centre` (pinhole camera, focal length 300 px, principal point `centre`).
inline cv::Matx33d plate_view(double scale, double roll_deg, double tilt_x_deg, double tilt_y_deg, cv::Point2d centre,
                              cv::Size artwork)
{
  const double f = 300.0, r = roll_deg * CV_PI / 180, a = tilt_x_deg * CV_PI / 180, b = tilt_y_deg * CV_PI / 180;
  const cv::Matx33d Rz(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
  const cv::Matx33d Rx(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a));
  const cv::Matx33d Ry(std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b));
  const cv::Matx33d R = Rx * Ry * Rz;
  const cv::Matx33d K(f, 0, centre.x, 0, f, centre.y, 0, 0, 1);
  const cv::Matx33d plane(R(0, 0), R(0, 1), 0, R(1, 0), R(1, 1), 0, R(2, 0), R(2, 1), f / scale);
  const cv::Matx33d to_centre(1, 0, -(artwork.width - 1) / 2.0, 0, 1, -(artwork.height - 1) / 2.0, 0, 0, 1);
  return K * plane * to_centre;
}

inline cv::Mat marker_image(const std::uint8_t *data, std::size_t size)
{
  const auto at = [&](std::size_t k) { return byte_at(data, size, k); };
  const cv::Mat &artwork = artwork_bgr(at(0) % 8);
  const bool grey = (at(0) & 8) != 0;
  const int width = 64 + at(1) * 448 / 255, height = 48 + at(2) * 336 / 255;
  // Plates 0.15 to 1 times the course artwork's 250 px, whatever the artwork's own size.
  const double scale = (0.15 + 0.85 * at(3) / 255.0) * kArtworkSizePx / artwork.cols;
  const double roll = at(4) * 360.0 / 256, tilt_x = (at(5) - 128) * 80.0 / 128, tilt_y = (at(6) - 128) * 80.0 / 128;
  // The centre anywhere from a quarter of the image beyond its left (top) border to as far beyond its right (bottom).
  const cv::Point2d centre(width * (at(7) / 127.5 - 0.5), height * (at(8) / 127.5 - 0.5));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar::all(at(10)));
  cv::warpPerspective(artwork, image, cv::Mat(plate_view(scale, roll, tilt_x, tilt_y, centre, artwork.size())),
                      image.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  if (at(13) > 0)
    cv::rectangle(image, cv::Rect(at(11) * width / 256, at(12) * height / 256, at(13) * width / 512, at(14) * height / 512),
                  cv::Scalar(at(14), at(11), at(12)), cv::FILLED);
  if (at(9) > 0) {
    cv::Mat noise(image.size(), CV_16SC3);
    cv::RNG rng(at(9));
    rng.fill(noise, cv::RNG::NORMAL, 0.0, at(9) % 64);
    cv::Mat noisy;
    image.convertTo(noisy, CV_16SC3);
    cv::Mat(noisy + noise).convertTo(image, CV_8UC3);
  }
  for (std::size_t k = 15; k + 2 < size; k += 3)
    image.at<cv::Vec3b>(data[k] % height, data[k + 1] % width) = cv::Vec3b::all(data[k + 2]);
  if (grey)
    cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  return image;
}

/// The image of a fuzz input (see the layout above): raw pixels at most 256 x 192, markers 512 x 384.
inline cv::Mat image_from(const std::uint8_t *data, std::size_t size)
{
  if (size > 0 && data[0] % 2 == 1)
    return marker_image(data + 1, size - 1);
  return raw_image(size > 0 ? data + 1 : data, size > 0 ? size - 1 : 0);
}

/// The marker kind a marker input shows (index into marker_kind_names()), -1 for raw pixels.
inline int marker_of(const std::uint8_t *data, std::size_t size)
{
  return size > 0 && data[0] % 2 == 1 ? (size > 1 ? data[1] % 8 % 5 : 0) : -1;
}

}  // namespace vservo::fuzz
