// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// vservo_bench's tables of detection on rendered views of the closed loop's motions: the
// textured marker's full-frame detect(), what `vservo servo --marker texture` sees, and
// AprilTag's full-frame and tracking-mode times.

#include <filesystem>
#include <vector>

namespace vservo::bench {

/// For every motion file, two sets of views rendered with the project's default texture
/// (Klimt) and background:
///  - follower: poses 0, every, 2 every, ... from the camera of a loop that follows the marker
///    ideally one pose late (the first frame's camera-to-marker pose, q0 and the first pose,
///    kept relative to the marker's previous pose): the plate as in the first frame, shifted
///    by one pose's motion, as the closed loop sees it;
///  - q0: the first 10 poses from the arm's start camera, the views measure_detection_time
///    (`--tau auto`) renders; on the fast motions the plate leaves the image.
/// Each view's detect() is timed `repeats` times (median). Prints per motion and set the
/// views, how many were found with every point within 1 px of its exact projection, the
/// largest point error, the median, 90th percentile and largest wall time, and the median and
/// largest processor time. Then the AprilTag marker on the follower views, full-frame detect()
/// and track() from the answer on the view one pose before.
void print_loop_view_table(const std::vector<std::filesystem::path> &motions, int every, int repeats);

}  // namespace vservo::bench
