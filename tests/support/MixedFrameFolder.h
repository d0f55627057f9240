// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A folder of frames good and bad for the frame-input tests: images read back in sorted order,
// and files that look like images but cannot be read.

#include <filesystem>
#include <fstream>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/ScratchDirectory.h"

namespace vservo::test {

/// A small BGR image whose colour tells `value`.
inline cv::Mat test_image(int value) { return cv::Mat(48, 64, CV_8UC3, cv::Scalar(value, 255 - value, 40)); }

/// `dir` given good images, a zero-byte PNG, a truncated PNG, a truncated JPEG and a text file
/// with an image name; its path.
inline std::filesystem::path mixed_directory(const ScratchDirectory &dir)
{
  cv::imwrite((dir / "b_good.png").string(), test_image(10));
  cv::imwrite((dir / "a_good.png").string(), test_image(200));
  std::ofstream(dir / "c_empty.png");
  std::vector<uchar> png, jpg;
  cv::imencode(".png", test_image(90), png);
  cv::imencode(".jpg", test_image(90), jpg);
  std::ofstream(dir / "d_cut.png", std::ios::binary).write(reinterpret_cast<const char *>(png.data()), png.size() / 2);
  std::ofstream(dir / "e_cut.jpg", std::ios::binary).write(reinterpret_cast<const char *>(jpg.data()), jpg.size() - 40);
  std::ofstream(dir / "f_text.png") << "not an image";
  std::ofstream(dir / "notes.txt") << "ignored: not an image file name";
  return dir.path();
}

}  // namespace vservo::test
