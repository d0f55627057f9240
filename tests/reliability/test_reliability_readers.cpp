// SPDX-License-Identifier: GPL-2.0-or-later
// Every file reader of the project, fed what a careless or unlucky user gives it: a directory,
// an empty file, a file starting with a UTF-8 byte-order mark (accepted), a hexadecimal number,
// a value out of range and random bytes. Each bad input is refused with one line that names the
// file and, where the file has lines, the line; the BOM file reads like the file without it.

#include <cctype>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/texture/TextureMarkerDetector.h>
#include <vservo/io/FrameSource.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/io/ImageFile.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/synth/SequenceSpec.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

struct TextReader {
  std::string name;
  std::string file_name;
  std::function<void(const fs::path &)> read;
  std::string valid;         ///< a good file
  std::string hexadecimal;   ///< a good file but for one number written in hexadecimal, on line `bad_line`
  std::string out_of_range;  ///< a good file but for one value outside its range, on line `bad_line`
  int bad_line;
};

const std::string kGtRow = "f.png,1,1,0.9,1,0,0,0,1,0,0,0,1,5,5,1,1,9,1,9,9,1,9";

std::vector<TextReader> text_readers()
{
  const std::string gt = ground_truth_header() + "\n";
  const std::string det = detection_header() + "\n";
  return {
      {"motion file", "m.txt", [](const fs::path &p) { load_motion_file(p); }, "0 0 0 0 0 0\n0 0 0.1 0 0 0\n",
       "0 0 0 0 0 0\n0 0 0x10 0 0 0\n", "0 0 0 0 0 0\n0 0 1000 0 0 0\n", 2},
      {"ground truth", "gt.csv", [](const fs::path &p) { load_ground_truth(p); }, gt + kGtRow + "\n",
       gt + "f.png,1,1,0.9,0x1,0,0,0,1,0,0,0,1,5,5,1,1,9,1,9,9,1,9\n",
       gt + "f.png,1,1,0.9,1,0,0,0,1,0,0,0,1,5,5,1e308,1,9,1,9,9,1,9\n", 2},
      {"detections", "d.csv", [](const fs::path &p) { load_detections(p); }, det + "f.png,0,1.5,,,,,,,,,,\n",
       det + "f.png,0,0x1,,,,,,,,,,\n", det + "f.png,0,-3,,,,,,,,,,\n", 2},
      {"sequence spec", "s.yml", [](const fs::path &p) { load_sequence_spec(p); }, "%YAML:1.0\nframes: 3\n",
       "%YAML:1.0\nframes: 0x10\n", "%YAML:1.0\ndistance_m: [0.01, 3]\n", 2},
      {"detector config", "c.yml", [](const fs::path &p) { make_detector("color", p.string()); },
       "%YAML:1.0\nscan_step: 4\n", "%YAML:1.0\nscan_step: 0x4\n", "%YAML:1.0\nscan_step: 99\n", 2},
  };
}

struct ImageReader {
  std::string name;
  std::function<void(const fs::path &)> read;
};

std::vector<ImageReader> image_readers()
{
  return {
      {"marker texture", [](const fs::path &p) { read_colour_image(p.string(), "marker texture"); }},
      {"texture reference", [](const fs::path &p) { read_texture_reference(p.string()); }},
      {"detect frame", [](const fs::path &p) {
         const Frame frame = read_image_frame(p);
         if (!frame.error.empty())
           throw std::runtime_error(p.string() + ": " + frame.error);
       }},
  };
}

/// The reader's one-line message for `path`, or "" when it read the file.
std::string message_of(const std::function<void(const fs::path &)> &read, const fs::path &path)
{
  try {
    read(path);
    return "";
  } catch (const std::exception &e) {
    return e.what();
  }
}

bool printable_single_line(const std::string &text)
{
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return false;
  return true;
}

/// The file name and, when `line` > 0, "PATH:LINE:"; "PATH:<some line>:" when `line` is -1.
bool names_file_and_line(const std::string &message, const fs::path &path, int line)
{
  const std::size_t at = message.find(path.string());
  if (at == std::string::npos || line == 0)
    return at != std::string::npos;
  if (line > 0)
    return message.find(path.string() + ":" + std::to_string(line) + ":") != std::string::npos;
  std::size_t end = at + path.string().size();
  if (end >= message.size() || message[end] != ':')
    return false;
  const std::size_t digits_end = message.find_first_not_of("0123456789", end + 1);
  return digits_end != std::string::npos && digits_end > end + 1 && message[digits_end] == ':';
}

TEST(ReliabilityReaders, EveryTextReaderRefusesBadInputsWithFileAndLine)
{
  const test::ScratchDirectory dir("readers-text");
  std::size_t tried = 0, failures = 0;
  for (const TextReader &reader : text_readers()) {
    const auto expect_refused = [&](const std::string &what, const fs::path &path, int line) {
      ++tried;
      const std::string message = message_of(reader.read, path);
      const bool ok = !message.empty() && printable_single_line(message) && names_file_and_line(message, path, line);
      failures += ok ? 0 : 1;
      EXPECT_TRUE(ok) << reader.name << ", " << what << ": '" << message << "'";
    };
    const fs::path file = dir / reader.file_name;
    ASSERT_EQ(message_of(reader.read, test::write_file(file, reader.valid)), "") << reader.name;
    ++tried;
    EXPECT_EQ(message_of(reader.read, test::write_file(file, "\xEF\xBB\xBF" + reader.valid)), "")
        << reader.name << " with a UTF-8 BOM";
    fs::create_directories(dir / "a_directory");
    expect_refused("a directory", dir / "a_directory", 0);
    EXPECT_NE(message_of(reader.read, dir / "a_directory").find("is a directory"), std::string::npos);
    expect_refused("an empty file", test::write_file(file, ""), 1);
    expect_refused("a hexadecimal number", test::write_file(file, reader.hexadecimal), reader.bad_line);
    EXPECT_NE(message_of(reader.read, file).find("0x"), std::string::npos) << reader.name;
    expect_refused("a value out of range", test::write_file(file, reader.out_of_range), reader.bad_line);
    for (unsigned seed = 1; seed <= 20; ++seed)
      expect_refused("random bytes " + std::to_string(seed), test::write_file(file, test::random_bytes(300, seed)), -1);
  }
  std::cout << "checked " << tried << " inputs on " << text_readers().size()
            << " text readers (motion file, ground truth, detections, sequence spec, detector config): BOM accepted, "
               "directory, empty, hexadecimal, out-of-range and random-byte files refused with file:line, "
            << failures << " failures\n";
}

TEST(ReliabilityReaders, EveryImageReaderRefusesBadFilesNamingThem)
{
  const test::ScratchDirectory dir("readers-image");
  const fs::path good = dir / "good.png";
  ASSERT_TRUE(cv::imwrite(good.string(), cv::Mat(40, 40, CV_8UC3, cv::Scalar(10, 200, 30))));
  std::string corrupt_header = test::read_file(good);
  corrupt_header[1] = 'X';
  const std::vector<std::pair<std::string, fs::path>> bad{
      {"is a directory", dir / "folder.png"},
      {"empty file", test::write_file(dir / "empty.png", "")},
      {"not a PNG file", test::write_file(dir / "text.png", "this is text, not an image\n")},
      {"not a PNG file", test::write_file(dir / "header.png", corrupt_header)},
      {"not a JPEG file", test::write_file(dir / "random.jpg", test::random_bytes(2000, 7))},
      {"truncated PNG", test::write_file(dir / "cut.png", test::read_file(good).substr(0, 60))},
  };
  fs::create_directories(dir / "folder.png");
  std::size_t tried = 0, failures = 0;
  for (const ImageReader &reader : image_readers()) {
    EXPECT_EQ(message_of(reader.read, good), "") << reader.name;
    for (const auto &[expected, path] : bad) {
      ++tried;
      const std::string message = message_of(reader.read, path);
      const bool ok = message.find(path.string()) != std::string::npos &&
                      message.find(expected) != std::string::npos && printable_single_line(message);
      failures += ok ? 0 : 1;
      EXPECT_TRUE(ok) << reader.name << ": '" << message << "', expected '" << expected << "'";
    }
  }
  std::cout << "checked " << tried << " bad image files on " << image_readers().size()
            << " image readers (texture, texture reference, detect frame): each named with what is wrong, "
            << failures << " failures\n";
}

TEST(ReliabilityReaders, DetectReportsEachBadFrameInItsRowGoesOnAndKeepsLibraryNoiseOff)
{
  const test::ScratchDirectory dir("readers-batch");
  const cv::Mat image(60, 80, CV_8UC3, cv::Scalar(40, 90, 160));
  fs::create_directories(dir / "frames");
  ASSERT_TRUE(cv::imwrite((dir / "frames" / "a.png").string(), image));
  ASSERT_TRUE(cv::imwrite((dir / "frames" / "c.png").string(), image));
  std::string corrupt = test::read_file(dir / "frames" / "a.png");
  corrupt[0] = 'X';
  test::write_file(dir / "frames" / "b.png", corrupt);
  test::write_file(dir / "clip.avi", test::random_bytes(5000, 3));  // a video that will not open
  const test::CommandResult run = test::run_vservo("detect --marker color --out '" + (dir / "d.csv").string() + "' '" +
                                                   (dir / "frames").string() + "' '" + (dir / "clip.avi").string() +
                                                   "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<DetectionRecord> rows = load_detections(dir / "d.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].frame, "b.png");
  EXPECT_EQ(rows[1].status, DetectionStatus::unreadable);
  EXPECT_EQ(rows[2].frame, "c.png");  // the frame after the bad one is still processed
  EXPECT_NE(rows[2].status, DetectionStatus::unreadable);
  EXPECT_EQ(rows[3].status, DetectionStatus::unreadable);
  EXPECT_NE(run.output.find("b.png: not a PNG file"), std::string::npos) << run.output;
  // Only vservo's own lines: no OpenCV, FFmpeg or GStreamer warning about the video.
  std::istringstream lines(run.output);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(line.rfind("detect: ", 0), 0u) << "not a line of vservo's: " << line;
}

}  // namespace
}  // namespace vservo
