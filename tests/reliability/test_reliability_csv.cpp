// SPDX-License-Identifier: GPL-2.0-or-later
// CSV cells are RFC 4180: a name with a comma, a quote, a line break or blanks at its ends is
// written quoted and read back exactly, by the project's reader and by Python's csv module
// (the plot and report scripts), and the frame names of one detect run are unique.

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/CsvCells.h>
#include <vservo/io/GroundTruth.h>

namespace vservo {
namespace {

const std::vector<std::string> &awkward_names()
{
  static const std::vector<std::string> names{
      "shot,1.png", "say \"cheese\".png", " leading blank.png", "trailing blank.png ", "two\nlines.png",
      "crlf\r\nname.png", "tab\tinside.png", "\xC3\xBCnicode \xE2\x80\x94 name.png", "\"\".png", ",", "plain.png"};
  return names;
}

TEST(ReliabilityCsv, AwkwardCellsRoundTripThroughSplitCells)
{
  for (const std::string &name : awkward_names()) {
    const std::string record = csv::cell(name) + "," + csv::cell("x") + ",";
    const std::vector<std::string> cells = csv::split_cells(record);
    ASSERT_EQ(cells.size(), 3u) << record;
    EXPECT_EQ(cells[0], name) << record;
    EXPECT_EQ(cells[1], "x");
    EXPECT_EQ(cells[2], "");
  }
  EXPECT_EQ(csv::cell("plain.png"), "plain.png");  // quoted only when needed
  EXPECT_THROW(csv::split_cells("\"open,1"), std::invalid_argument);
  EXPECT_THROW(csv::split_cells("\"closed\"junk,1"), std::invalid_argument);
  EXPECT_THROW(csv::split_cells("in\"side,1"), std::invalid_argument);
}

TEST(ReliabilityCsv, DetectionsAndGroundTruthWithAwkwardFrameNamesReadBack)
{
  const test::ScratchDirectory dir("csv-round-trip");
  std::ostringstream detections, truth_text;
  detections << detection_csv_header(false) << '\n';
  std::vector<GroundTruthFrame> truth;
  for (const std::string &name : awkward_names()) {
    DetectionRecord record;
    record.frame = name;
    record.status = DetectionStatus::not_found;
    record.ms = 1.5;
    write_detection_row(detections, record);
    GroundTruthFrame frame;
    frame.frame = name;
    truth.push_back(frame);
  }
  write_ground_truth(truth_text, truth);
  const std::vector<DetectionRecord> back = load_detections(test::write_file(dir / "d.csv", detections.str()));
  const std::vector<GroundTruthFrame> truth_back =
      load_ground_truth(test::write_file(dir / "gt.csv", truth_text.str()));
  ASSERT_EQ(back.size(), awkward_names().size());
  ASSERT_EQ(truth_back.size(), awkward_names().size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].frame, awkward_names()[k]);
    EXPECT_EQ(truth_back[k].frame, awkward_names()[k]);
  }
  // Python's csv module (the plot and report scripts) reads the same names.
  const std::string script = "import csv,sys; rows=list(csv.DictReader(open(sys.argv[1],newline=''))); "
                             "sys.stdout.write(repr([r['frame'] for r in rows]))";
  const test::CommandResult python = test::run_command(std::string(VSERVO_PYTHON_INTERPRETER) + " -c \"" + script +
                                                       "\" '" + (dir / "d.csv").string() + "'");
  ASSERT_EQ(python.exit_code, 0) << python.output;
  EXPECT_NE(python.output.find("'shot,1.png'"), std::string::npos) << python.output;
  EXPECT_NE(python.output.find("'two\\nlines.png'"), std::string::npos) << python.output;
  EXPECT_NE(python.output.find("'say \"cheese\".png'"), std::string::npos) << python.output;
}

TEST(ReliabilityCsv, DetectWritesUniqueReadableNamesForAwkwardAndCollidingFiles)
{
  const test::ScratchDirectory dir("csv-detect");
  const cv::Mat image(40, 50, CV_8UC3, cv::Scalar(30, 120, 200));
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  for (const char *name : {"a/shot,1.png", "a/same.png", "b/same.png", "b/say \"hi\".png"})
    ASSERT_TRUE(cv::imwrite((dir / name).string(), image));
  const test::CommandResult run = test::run_vservo("detect --marker color --out '" + (dir / "d.csv").string() + "' '" +
                                                   (dir / "a").string() + "' '" + (dir / "b").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<DetectionRecord> rows = load_detections(dir / "d.csv");  // throws on a duplicate name
  ASSERT_EQ(rows.size(), 4u);
  std::vector<std::string> names;
  for (const DetectionRecord &r : rows)
    names.push_back(r.frame);
  EXPECT_NE(std::find(names.begin(), names.end(), "shot,1.png"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "say \"hi\".png"), names.end());
  // The two same.png are told apart by their paths as given.
  EXPECT_NE(std::find(names.begin(), names.end(), (dir / "a" / "same.png").string()), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), (dir / "b" / "same.png").string()), names.end());

  const test::CommandResult twice = test::run_vservo("detect --marker color --out '" + (dir / "e.csv").string() +
                                                     "' '" + (dir / "a").string() + "' '" +
                                                     (dir / "a" / "same.png").string() + "'");
  EXPECT_EQ(twice.exit_code, 1) << twice.output;
  EXPECT_NE(twice.output.find("is given twice"), std::string::npos) << twice.output;
}

}  // namespace
}  // namespace vservo
