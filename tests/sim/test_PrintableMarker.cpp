// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo texture --print`: the PDF page prints the marker's 250 mm plate at true size. The
// sizes are read back from the file as a PDF reader would: the page box, the matrix that
// places the image (1 pt = 1/72 in) and the image's samples.

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"

namespace vservo {
namespace {

namespace fs = std::filesystem;

constexpr double kMmPerPoint = 25.4 / 72.0;

// The PDF's operators are plain "number number ... keyword" text: a token reader is enough
// (std::regex is avoided: GCC 12 warns inside <regex> in the sanitizer build).
std::vector<double> numbers_after(const std::string &text, const std::string &prefix, std::size_t count)
{
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos)
    return {};
  std::istringstream in(text.substr(at + prefix.size(), 200));
  std::vector<double> values(count);
  for (double &value : values)
    if (!(in >> value))
      return {};
  return values;
}

std::vector<double> numbers_before(const std::string &text, const std::string &suffix, std::size_t count)
{
  const std::size_t at = text.find(suffix);
  if (at == std::string::npos)
    return {};
  const std::size_t line_start = text.rfind('\n', at);
  std::istringstream in(text.substr(line_start == std::string::npos ? 0 : line_start + 1,
                                    at - (line_start == std::string::npos ? 0 : line_start + 1)));
  std::vector<std::string> tokens;
  for (std::string token; in >> token;)
    tokens.push_back(token);
  if (tokens.size() < count)
    return {};
  std::vector<double> values;
  for (std::size_t k = tokens.size() - count; k < tokens.size(); ++k)
    values.push_back(std::stod(tokens[k]));
  return values;
}

TEST(PrintableMarker, ThePlateIs250mmOnAnA3Page)
{
  const test::ScratchDirectory dir;
  const test::CommandResult run = test::run_vservo("texture --marker color --print " + (dir / "m.pdf").string() +
                                                   " --out " + (dir / "m.png").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string pdf = test::read_file(dir / "m.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u);

  const std::vector<double> box = numbers_after(pdf, "/MediaBox [0 0 ", 2);
  ASSERT_EQ(box.size(), 2u);
  EXPECT_NEAR(box[0] * kMmPerPoint, 297.0, 0.01);
  EXPECT_NEAR(box[1] * kMmPerPoint, 420.0, 0.01);
  // "a 0 0 d e f cm /Marker Do": the image's unit square scaled to a x d points at (e, f).
  const std::vector<double> matrix = numbers_before(pdf, " cm /Marker Do", 6);
  ASSERT_EQ(matrix.size(), 6u);
  EXPECT_EQ(matrix[1], 0.0);
  EXPECT_EQ(matrix[2], 0.0);
  const std::vector<double> placed = {matrix[0], matrix[3], matrix[4], matrix[5]};
  ASSERT_EQ(placed.size(), 4u);
  EXPECT_NEAR(placed[0] * kMmPerPoint, 250.0, 0.01);
  EXPECT_NEAR(placed[1] * kMmPerPoint, 250.0, 0.01);
  EXPECT_NEAR((placed[2] + placed[0] / 2) * kMmPerPoint, 297.0 / 2, 0.01);
  EXPECT_NEAR((placed[3] + placed[1] / 2) * kMmPerPoint, 420.0 / 2, 0.01);
  EXPECT_NE(pdf.find("/PrintScaling /None"), std::string::npos);

  // The image's samples are the artwork's pixels, one per pixel, top row first.
  const cv::Mat artwork = cv::imread((dir / "m.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(artwork.size(), cv::Size(250, 250));
  EXPECT_EQ(numbers_after(pdf, "/Width ", 1), std::vector<double>{250});
  EXPECT_EQ(numbers_after(pdf, "/Height ", 1), std::vector<double>{250});
  const std::size_t stream = pdf.find("stream\n", pdf.find("/Subtype /Image")) + 7;
  ASSERT_LT(stream + 250 * 250 * 3, pdf.size());
  std::size_t mismatches = 0;
  for (int i = 0; i < 250; ++i)
    for (int j = 0; j < 250; ++j)
      for (int c = 0; c < 3; ++c)
        mismatches += static_cast<unsigned char>(pdf[stream + (i * 250 + j) * 3 + c]) !=
                      artwork.at<cv::Vec3b>(i, j)[2 - c];
  EXPECT_EQ(mismatches, 0u);

  // Every cross-reference entry points at its object, as a reader seeks them.
  const std::size_t xref = static_cast<std::size_t>(numbers_after(pdf, "startxref\n", 1).at(0));
  ASSERT_EQ(pdf.compare(xref, 4, "xref"), 0);
  std::istringstream table(pdf.substr(xref));
  std::string word;
  int first = 0, count = 0;
  table >> word >> first >> count;
  ASSERT_EQ(count, 7);
  for (int k = 0; k < count; ++k) {
    std::size_t offset = 0;
    std::string generation, kind;
    table >> offset >> generation >> kind;
    if (kind == "n") {
      EXPECT_EQ(pdf.compare(offset, std::to_string(k).size() + 6, std::to_string(k) + " 0 obj"), 0) << "object " << k;
    }
  }
}

TEST(PrintableMarker, OnlyPdfIsWritten)
{
  const test::ScratchDirectory dir;
  const test::CommandResult run = test::run_vservo("texture --marker color --print " + (dir / "m.png").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(".pdf"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "m.png"));
}

}  // namespace
}  // namespace vservo
