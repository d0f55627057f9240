// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The real sequences of ../shared/data/real for the tests that use them: each sequence's
// ground truth is checked against its frame folder, and a frame that cannot be read is an
// error naming it, so a hollow or re-curated copy of the data fails instead of checking
// nothing.

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "support/SharedData.h"
#include <vservo/io/GroundTruth.h>

namespace vservo::test {

/// How many frames a real sequence has and how many of them are trusted: the course data as
/// curated (../shared/data/real/PROVENANCE.txt). A re-curation changes these on purpose.
struct RealSequenceCounts {
  const char *sequence;
  std::size_t frames;
  std::size_t trusted;
};

inline constexpr RealSequenceCounts kRealSequences[] = {
    {"marker_color", 15, 15},     {"marker_color_hard", 26, 26},     {"marker_corny", 15, 13},
    {"marker_corny_hard", 26, 26}, {"marker_thickline", 15, 15},     {"marker_thickline_hard", 26, 24},
    {"marker_thinline", 15, 15},  {"marker_thinline_hard", 26, 26},
};

inline const RealSequenceCounts &real_sequence_counts(const std::string &sequence)
{
  for (const RealSequenceCounts &counts : kRealSequences)
    if (sequence == counts.sequence)
      return counts;
  throw std::invalid_argument("no real sequence '" + sequence + "' in tests/support/RealSequence.h");
}

inline std::filesystem::path real_data_dir() { return shared_data_dir() / "real"; }

inline std::filesystem::path real_ground_truth_path(const std::string &sequence)
{
  return real_data_dir() / "ground_truth" / (sequence + ".csv");
}

/// "a, b, c and 4 more": at most five names of a list for a message.
inline std::string some_names(const std::vector<std::string> &names)
{
  std::string text;
  for (std::size_t k = 0; k < names.size() && k < 5; ++k)
    text += (k ? ", " : "") + names[k];
  if (names.size() > 5)
    text += " and " + std::to_string(names.size() - 5) + " more";
  return text;
}

/// The ground-truth rows of ../shared/data/real/<sequence>, checked against its folder. Throws
/// naming the file when it is missing or has no rows, and naming the frames when a row's frame
/// is not in the folder or an image of the folder has no row.
inline std::vector<GroundTruthFrame> real_ground_truth(const std::string &sequence)
{
  const std::filesystem::path csv = real_ground_truth_path(sequence), folder = real_data_dir() / sequence;
  if (!std::filesystem::is_regular_file(csv))
    throw std::runtime_error("ground truth " + csv.string() + " is missing");
  if (!std::filesystem::is_directory(folder))
    throw std::runtime_error("frame folder " + folder.string() + " is missing");
  std::vector<GroundTruthFrame> rows = load_ground_truth(csv);
  if (rows.empty())
    throw std::runtime_error("ground truth " + csv.string() + " has no rows (one per frame of " + folder.string() +
                             " expected)");
  std::set<std::string> images;
  for (const auto &entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".png")
      images.insert(entry.path().filename().string());
  std::vector<std::string> without_image, without_row;
  for (const GroundTruthFrame &row : rows)
    if (!images.erase(row.frame))
      without_image.push_back(row.frame);
  without_row.assign(images.begin(), images.end());
  if (!without_image.empty())
    throw std::runtime_error(std::to_string(without_image.size()) + " frames of " + csv.string() + " are not in " +
                             folder.string() + ": " + some_names(without_image));
  if (!without_row.empty())
    throw std::runtime_error(std::to_string(without_row.size()) + " images of " + folder.string() + " have no row in " +
                             csv.string() + ": " + some_names(without_row));
  return rows;
}

/// The row of `frame` in the ground truth `rows` of `sequence`; throws naming both when there is none.
inline const GroundTruthFrame &ground_truth_row(const std::vector<GroundTruthFrame> &rows, const std::string &sequence,
                                                const std::string &frame)
{
  const auto row = std::find_if(rows.begin(), rows.end(), [&](const GroundTruthFrame &r) { return r.frame == frame; });
  if (row == rows.end())
    throw std::runtime_error("frame " + frame + " has no row in " + real_ground_truth_path(sequence).string());
  return *row;
}

/// ../shared/data/real/<sequence>/<frame> in colour; throws naming the path when it cannot be read.
inline cv::Mat read_real_frame(const std::string &sequence, const std::string &frame)
{
  const std::filesystem::path path = real_data_dir() / sequence / frame;
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (image.empty())
    throw std::runtime_error("cannot read frame " + path.string());
  return image;
}

}  // namespace vservo::test
