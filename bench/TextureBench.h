// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// vservo_bench's extra tables for the texture marker: tracking mode, and the keypoint types
// compared on the real sequences.

#include <filesystem>
#include <string>

#include <vservo/features/MarkerDetector.h>

namespace vservo::bench {

/// Two rows for one sequence: tracking mode as `vservo detect --track` runs it (each frame
/// from the previous frame's answer; the real sequences jump by tens to hundreds of pixels, so
/// most frames fall back to full detection), and a small-motion tracking step (each frame
/// from its own full-frame detection moved by 10 px: the cost when the marker moved little,
/// as in the closed loop).
void print_tracking_rows(MarkerDetector &detector, const std::string &sequence, const std::filesystem::path &frames,
                         const std::filesystem::path &ground_truth, int repeats);

/// The texture detector with ORB, AKAZE and SIFT keypoints (everything else equal) on the
/// marker_corny* sequences of `real`: success, point errors, median ms.
void print_feature_comparison(const std::string &reference, const std::filesystem::path &real, int repeats);

}  // namespace vservo::bench
