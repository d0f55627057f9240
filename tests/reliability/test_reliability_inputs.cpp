// SPDX-License-Identifier: GPL-2.0-or-later
// Inputs that could block or run unbounded are refused at once: a FIFO (whose open waits for a
// writer), a device, a loop of symbolic links, given to every reader of input files; images
// with data after their end marker are read as the image libraries read them, a corrupt one
// is refused with the library's own reason; a request whose parts are each within bounds but
// whose product is days of work is refused before it starts.

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/stat.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/core/ImageInput.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path &path) { return "'" + path.string() + "'"; }

const std::string kMotion = std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt";

/// A command line with one input file named by `input`.
struct Reader {
  std::string what;
  std::function<std::string(const fs::path &input, const fs::path &dir)> command;
};

std::vector<Reader> readers()
{
  return {
      {"detect INPUT", [](const fs::path &in, const fs::path &d) {
         return "detect --marker color --out " + q(d / "d.csv") + " " + q(in);
       }},
      {"detect --camera", [](const fs::path &in, const fs::path &d) {
         return "detect --marker color --camera " + q(in) + " --out " + q(d / "d.csv");
       }},
      {"detect --camera-params", [](const fs::path &in, const fs::path &d) {
         return "detect --marker color --camera-params " + q(in) + " --out " + q(d / "d.csv") + " " + q(d / "frame.png");
       }},
      {"detect --config", [](const fs::path &in, const fs::path &d) {
         return "detect --marker color --config " + q(in) + " --out " + q(d / "d.csv") + " " + q(d / "frame.png");
       }},
      {"track --motion", [](const fs::path &in, const fs::path &d) {
         return "track --motion " + q(in) + " --points 1 --dt 0.1 --out " + q(d / "t");
       }},
      {"eval --detections", [](const fs::path &in, const fs::path &d) {
         return "eval --detections " + q(in) + " --gt " + q(d / "gt.csv") + " --out " + q(d / "e");
       }},
      {"eval --gt", [](const fs::path &in, const fs::path &d) {
         return "eval --detections " + q(d / "d0.csv") + " --gt " + q(in) + " --out " + q(d / "e");
       }},
      {"synth --spec", [](const fs::path &in, const fs::path &d) {
         return "synth --marker color --spec " + q(in) + " --frames 1 --out " + q(d / "s");
       }},
      {"servo --texture", [](const fs::path &in, const fs::path &d) {
         return "servo --marker color --motion " + kMotion + " --dt 0.05 --tau 0.003 --texture " + q(in) + " --out " +
                q(d / "sv");
       }},
      {"servo --background", [](const fs::path &in, const fs::path &d) {
         return "servo --marker color --motion " + kMotion + " --dt 0.05 --tau 0.003 --background " + q(in) +
                " --out " + q(d / "sv");
       }},
  };
}

TEST(ReliabilityInputs, FifosDevicesAndSymlinkLoopsAreRefusedAtOnce)
{
  const test::ScratchDirectory dir("special");
  cv::imwrite((dir / "frame.png").string(), cv::Mat(40, 40, CV_8UC3, cv::Scalar(9, 9, 9)));
  test::write_file(dir / "d0.csv", "frame,found,ms,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y\n");
  test::write_file(dir / "gt.csv", "frame,visible,trusted,ecc,h11,h12,h13,h21,h22,h23,h31,h32,h33,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y\n");
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(dir / "loop-b.png", dir / "loop-a.png");
  fs::create_symlink(dir / "loop-a.png", dir / "loop-b.png");
  const std::vector<std::pair<fs::path, std::string>> inputs{
      {fifo, "FIFO"}, {"/dev/zero", "character device"}, {dir / "loop-a.png", "loop of symbolic links"}};
  std::size_t runs = 0, failures = 0;
  for (const Reader &reader : readers()) {
    for (const auto &[input, expected] : inputs) {
      // /dev/zero is a character device: a camera may be one, so --camera tries it as one.
      const bool device_camera = reader.what == "detect --camera" && input == "/dev/zero";
      // `timeout`: a reader that blocks fails this test instead of hanging it.
      const test::CommandResult run =
          test::run_command("timeout 60 " + std::string(VSERVO_VSERVO_BINARY) + " " + reader.command(input, dir.path()));
      ++runs;
      const bool ok = run.exit_code != 0 && run.exit_code != 124 &&
                      std::count(run.output.begin(), run.output.end(), '\n') == 1 &&
                      (device_camera || run.output.find(expected) != std::string::npos) &&
                      run.output.find(input.string()) != std::string::npos;
      failures += ok ? 0 : 1;
      EXPECT_TRUE(ok) << reader.what << " " << input << ": exit " << run.exit_code << ", " << run.output;
    }
  }
  std::cout << "checked " << runs << " runs of " << readers().size()
            << " input readers given a FIFO, a device and a loop of symbolic links: refused at once in one line "
               "naming the path and what it is, "
            << failures << " failures\n";
}

TEST(ReliabilityInputs, ImagesWithTrailingDataAreReadAndCorruptOnesGiveTheLibrarysReason)
{
  const test::ScratchDirectory dir("trailing");
  const cv::Mat image(30, 50, CV_8UC3, cv::Scalar(10, 120, 200));
  std::size_t checked = 0;
  for (const char *ext : {".png", ".jpg"}) {
    const fs::path plain = dir / (std::string("plain") + ext);
    ASSERT_TRUE(cv::imwrite(plain.string(), image));
    const std::string bytes = test::read_file(plain);
    // A trailer after the end marker (IEND, EOI): cameras and editors append such data.
    const fs::path trailing = test::write_file(dir / (std::string("trailing") + ext), bytes + "TRAILER-DATA\n\x01\x02");
    std::string error;
    const cv::Mat read = decode_image_file(trailing, error);
    EXPECT_TRUE(error.empty()) << ext << ": " << error;
    EXPECT_EQ(read.size(), image.size()) << ext;
    ++checked;
    // Cut before the end: still refused as truncated.
    const fs::path cut = test::write_file(dir / (std::string("cut") + ext), bytes.substr(0, bytes.size() * 2 / 3));
    EXPECT_TRUE(decode_image_file(cut, error).empty()) << ext;
    EXPECT_NE(error.find("truncated"), std::string::npos) << ext << ": " << error;
    ++checked;
  }
  // A PNG whose image data is damaged (its IDAT chunk's bytes changed): libpng's reason.
  const std::string png = test::read_file(dir / "plain.png");
  std::string damaged = png;
  const std::size_t idat = damaged.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  for (std::size_t k = idat + 4; k < idat + 14 && k < damaged.size(); ++k)
    damaged[k] = static_cast<char>(damaged[k] ^ 0x5A);
  std::string error;
  EXPECT_TRUE(decode_image_file(test::write_file(dir / "damaged.png", damaged), error).empty());
  EXPECT_NE(error.find("libpng"), std::string::npos) << error;
  ++checked;
  std::cout << "checked " << checked << " image files (PNG and JPEG with data after the end marker, cut before it, "
            << "a damaged PNG): the trailer read as the libraries read it, cut files truncated, the damaged one "
               "refused with libpng's reason, 0 failures\n";
}

TEST(ReliabilityInputs, ASweepWhoseRunsTimesStepsIsDaysOfWorkIsRefusedBeforeItStarts)
{
  const test::ScratchDirectory dir("product");
  // 90000 poses (within a motion's bound) times the sweep's runs (within theirs).
  std::string text;
  for (int k = 0; k < 90000; ++k)
    text += "0 -0.819 1.649 0 0 -1.5707963267948966\n";
  const fs::path motion = test::write_file(dir / "long.txt", text);
  const test::CommandResult run =
      test::run_vservo("sweep --motion " + q(motion) + " --points 1,3 --dt-step 0.01 --out " + q(dir / "sweep"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("time steps in all"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("more than 10000000"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_FALSE(fs::exists(dir / "sweep"));
}

}  // namespace
}  // namespace vservo
