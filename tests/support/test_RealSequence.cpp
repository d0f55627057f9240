// SPDX-License-Identifier: GPL-2.0-or-later
// How the tests read the real sequences of ../shared/data (tests/support/RealSequence.h), on
// small trees made in the test's scratch folder: ground truth and folder must list the same
// frames, and a frame that cannot be read is an error naming it.

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/RealSequence.h"
#include "support/ScopedVariable.h"
#include "support/ScratchDirectory.h"

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::ScopedVariable;

std::string message_of(const std::function<void()> &call)
{
  try {
    call();
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

/// A sequence "seq" of two frames with rows, in `data`, a fake data folder; its path.
fs::path fake_sequence(const test::ScratchDirectory &data)
{
  fs::create_directories(data / "real" / "ground_truth");
  fs::create_directories(data / "real" / "seq");
  std::ofstream csv(data / "real" / "ground_truth" / "seq.csv");
  csv << ground_truth_header() << '\n';
  for (const char *frame : {"seq_01.png", "seq_02.png"}) {
    csv << frame << ",0,0" << std::string(20, ',') << '\n';
    cv::imwrite((data / "real" / "seq" / frame).string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(90)));
  }
  return data.path();
}

TEST(RealSequence, GroundTruthAndFolderMustListTheSameFrames)
{
  const test::ScratchDirectory scratch("data");
  const fs::path data = fake_sequence(scratch);
  const ScopedVariable variable("VSERVO_SHARED_DATA", data.c_str());
  ASSERT_EQ(test::real_ground_truth("seq").size(), 2u);
  EXPECT_EQ(test::ground_truth_row(test::real_ground_truth("seq"), "seq", "seq_02.png").frame, "seq_02.png");
  EXPECT_NE(message_of([] { test::ground_truth_row(test::real_ground_truth("seq"), "seq", "seq_03.png"); })
                .find("seq_03.png has no row in " + (data / "real/ground_truth/seq.csv").string()),
            std::string::npos);

  cv::imwrite((data / "real" / "seq" / "seq_03.png").string(), cv::Mat(8, 8, CV_8UC3));
  EXPECT_NE(message_of([] { test::real_ground_truth("seq"); }).find("1 images of " + (data / "real/seq").string() +
                                                                  " have no row"),
            std::string::npos);
  fs::remove(data / "real" / "seq" / "seq_03.png");
  fs::remove(data / "real" / "seq" / "seq_01.png");
  EXPECT_NE(message_of([] { test::real_ground_truth("seq"); }).find("1 frames of "), std::string::npos);
  EXPECT_NE(message_of([] { test::real_ground_truth("seq"); }).find(": seq_01.png"), std::string::npos);

  std::ofstream(data / "real" / "ground_truth" / "seq.csv") << ground_truth_header() << '\n';
  EXPECT_NE(message_of([] { test::real_ground_truth("seq"); }).find("seq.csv has no rows"), std::string::npos);
  EXPECT_NE(message_of([] { test::real_ground_truth("other"); }).find("other.csv is missing"), std::string::npos);
}

TEST(RealSequence, AnUnreadableFrameIsAnErrorNamingIt)
{
  const test::ScratchDirectory scratch("data");
  const fs::path data = fake_sequence(scratch);
  const ScopedVariable variable("VSERVO_SHARED_DATA", data.c_str());
  EXPECT_EQ(test::read_real_frame("seq", "seq_01.png").size(), cv::Size(8, 8));
  std::ofstream(data / "real" / "seq" / "seq_02.png") << "not an image";
  EXPECT_EQ(message_of([] { test::read_real_frame("seq", "seq_02.png"); }),
            "cannot read frame " + (data / "real/seq/seq_02.png").string());
}

}  // namespace
}  // namespace vservo
