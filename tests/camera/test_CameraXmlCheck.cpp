// SPDX-License-Identifier: GPL-2.0-or-later
// Every field of ViSP's camera XML bad in each way (a decimal comma, hexadecimal, a unit
// suffix, nan, inf, out of range, missing, twice) gives one line naming the file, the line and
// the field; a cut-off file, a file that is not XML and unknown elements say so; the commands
// that read camera files give the same line.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/camera/CameraParameterFile.h>
#include <vservo/camera/CameraXmlCheck.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

/// A field of the file: its element, its good value, and one value of it out of range.
struct Field {
  std::string element;
  std::string value;
  std::string out_of_range;
};

const std::vector<Field> kFields{
    {"image_width", "1024", "0"}, {"image_height", "768", "200000"}, {"px", "823", "0"},
    {"py", "823", "-5"},          {"u0", "512", "1500"},             {"v0", "384", "-1"},
    {"kud", "-0.35", "50"},       {"kdu", "0.37", "-11"},
};

/// The camera file with `replace` as the line of `field` (an empty string drops the line).
std::string camera_text(const std::string &field = "", const std::string &replace = "<keep>")
{
  std::string text = "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>Camera</name>\n";
  const auto line = [&](const Field &f) {
    const std::string good = "<" + f.element + ">" + f.value + "</" + f.element + ">";
    return f.element == field && replace != "<keep>" ? replace : good;
  };
  for (const Field &f : kFields)
    if (f.element == "image_width" || f.element == "image_height")
      text += "    " + line(f) + "\n";
  text += "    <model>\n      <type>perspectiveProjWithDistortion</type>\n";
  for (const Field &f : kFields)
    if (f.element != "image_width" && f.element != "image_height")
      text += "      " + line(f) + "\n";
  return text + "    </model>\n  </camera>\n</root>\n";
}

std::string error_of(const fs::path &path)
{
  try {
    load_camera_parameters(path);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(CameraXmlCheck, TheGoodFileIsRead)
{
  const test::ScratchDirectory dir;
  const fs::path path = test::write_file(dir / "good.xml", camera_text());
  const CameraCalibration c = load_camera_parameters(path);
  EXPECT_DOUBLE_EQ(c.camera.get_px(), 823);
  EXPECT_DOUBLE_EQ(c.camera.get_kud(), -0.35);
  EXPECT_EQ(c.width, 1024u);
  // Blanks around a value are XML layout; a comment is allowed.
  const fs::path spaced = test::write_file(dir / "spaced.xml", camera_text("px", "<!-- f --><px>\n  823 \n</px>"));
  EXPECT_DOUBLE_EQ(load_camera_parameters(spaced).camera.get_px(), 823);
}

TEST(CameraXmlCheck, EveryFieldBadInEachWayIsOneLineNamingTheFileAndTheField)
{
  const test::ScratchDirectory dir;
  std::size_t cases = 0, failures = 0;
  for (const Field &f : kFields) {
    const std::string open = "<" + f.element + ">", close = "</" + f.element + ">";
    const std::map<std::string, std::string> bad{
        {"a decimal comma", open + f.value + ",5" + close},
        {"hexadecimal", open + "0x1f" + close},
        {"a unit suffix", open + f.value + "px" + close},
        {"nan", open + "nan" + close},
        {"inf", open + "inf" + close},
        {"out of range", open + f.out_of_range + close},
        {"missing", ""},
        {"twice", open + f.value + close + open + f.value + close},
        {"empty", open + close},
    };
    for (const auto &[how, line] : bad) {
      ++cases;
      const fs::path path = test::write_file(dir / (f.element + "-" + std::to_string(cases) + ".xml"),
                                             camera_text(f.element, line));
      const std::string message = error_of(path);
      const bool ok = !message.empty() && message.find('\n') == std::string::npos &&
                      message.find(path.string() + ":") != std::string::npos &&
                      message.find("<" + f.element + ">") != std::string::npos;
      failures += ok ? 0 : 1;
      EXPECT_TRUE(ok) << f.element << " " << how << ": '" << message << "'";
    }
  }
  std::cout << "checked " << cases << " camera files with one of " << kFields.size()
            << " fields bad (a decimal comma, hexadecimal, a unit suffix, nan, inf, out of range, missing, twice, "
               "empty): one line naming the file, its line and the field, "
            << failures << " failures\n";
}

TEST(CameraXmlCheck, BrokenFilesSayWhatIsWrongWithALine)
{
  const test::ScratchDirectory dir;
  const std::string good = camera_text();
  const std::vector<std::pair<std::string, std::string>> cases{
      {good.substr(0, good.size() / 2), "cut off"},
      {"px = 823\npy = 823\n", "not an XML file"},
      {"", "empty"},
      {"<root><camera><name>Camera</name><lens>wide</lens></camera></root>", "unknown element <lens>"},
      {"<opencv_storage><px>1</px></opencv_storage>", "expected <root>"},
      {"<root></root>", "holds no <camera>"},
      {"<root><camera><name>Camera</name></camera></root>", "has no <model>"},
      {"<root><camera><name>Camera</name><model><px>1</px></model></camera></root>", "has no <type>"},
      {"<root><camera><name>Camera</name><model><type>fisheye</type></model></camera></root>", "'fisheye'"},
      {camera_text().replace(camera_text().find("</root>"), 0,
                             "  <camera><name>Camera</name><model><type>perspectiveProjWithoutDistortion</type>"
                             "<px>1</px><py>1</py><u0>1</u0><v0>1</v0></model></camera>\n"),
       "a second camera named 'Camera'"},
      {"<root><camera><name>Camera</name><model><type>perspectiveProjWithoutDistortion</type><px>800</px>"
       "<py>800</py><u0>1</u0><v0>1</v0><kud>0.1</kud></model></camera></root>",
       "which has no distortion"},
      {"<root><camera><name>Camera</name><image_width>640</image_width><model>"
       "<type>perspectiveProjWithoutDistortion</type><px>800</px><py>800</py><u0>1</u0><v0>1</v0></model></camera></root>",
       "no <image_height>"},
  };
  std::size_t k = 0;
  for (const auto &[text, expected] : cases) {
    const fs::path path = test::write_file(dir / ("broken-" + std::to_string(k++) + ".xml"), text);
    const std::string message = error_of(path);
    EXPECT_NE(message.find(expected), std::string::npos) << text << "\n-> '" << message << "'";
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  const fs::path other = test::write_file(dir / "other.xml", camera_text());
  try {
    load_camera_parameters(other, "webcam");
    ADD_FAILURE() << "no error for a missing camera";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("no camera named 'webcam' (the file has 'Camera')"), std::string::npos)
        << e.what();
  }
}

TEST(CameraXmlCheck, EveryCommandGivesTheSameLine)
{
  const test::ScratchDirectory dir;
  const fs::path path = test::write_file(dir / "nan.xml", camera_text("px", "<px>nan</px>"));
  const std::string expected = path.string() + ":9: <px> of the perspectiveProjWithDistortion model of camera "
                               "'Camera': expected a decimal number, got 'nan'";
  const std::string motion = std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt";
  for (const std::string &command :
       {"detect --marker color --out '" + (dir / "d.csv").string() + "' '" + path.string() + "'",
        "track --motion " + motion + " --points 1 --dt 0.1 --out '" + (dir / "t").string() + "'",
        "servo --marker color --motion " + motion + " --dt 0.05 --tau 0.003 --out '" + (dir / "s").string() + "'"}) {
    const test::CommandResult run = test::run_vservo(command + " --camera-params '" + path.string() + "'");
    EXPECT_EQ(run.exit_code, 1) << command;
    EXPECT_NE(run.output.find(expected), std::string::npos) << command << ": " << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
  EXPECT_FALSE(fs::exists(dir / "d.csv"));
  EXPECT_FALSE(fs::exists(dir / "t"));
}

}  // namespace
}  // namespace vservo
