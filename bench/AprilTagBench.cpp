// SPDX-License-Identifier: GPL-2.0-or-later
#include "AprilTagBench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include <vservo/core/Statistics.h>
#include <vservo/features/apriltag/AprilTagMarkerDetector.h>

namespace vservo::bench {
namespace {

namespace fs = std::filesystem;

const fs::path kBenchmark = "/usr/share/visp-images-data/ViSP-images/AprilTag/benchmark";

struct Family {
  const char *file;
  const char *name;
};
const Family kFamilies[] = {{"tag16_05", "16h5"},          {"tag21_07", "circle21h7"},  {"tag25_09", "25h9"},
                            {"tag36_11", "36h11"},         {"tag41_12", "standard41h12"}, {"tag48_12", "custom48h12"},
                            {"tag49_12", "circle49h12"},   {"tag52_13", "standard52h13"}};

std::string fixed(double value, int digits)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// Largest distance of a decoded corner to the benchmark's (corners_<family>.txt: an id line,
/// then four "x y" lines), over all tags; -1 when a tag is missing.
double worst_corner_error(const std::vector<DecodedTag> &tags, const fs::path &corners_file)
{
  std::ifstream in(corners_file);
  int id = 0;
  double x[8];
  double worst = 0.0;
  while (in >> id >> x[0] >> x[1] >> x[2] >> x[3] >> x[4] >> x[5] >> x[6] >> x[7]) {
    const auto tag = std::find_if(tags.begin(), tags.end(), [&](const DecodedTag &t) { return t.id == id; });
    if (tag == tags.end())
      return -1.0;
    for (int k = 0; k < 4; ++k)
      worst = std::max(worst, std::hypot(tag->corners[k].x - x[2 * k], tag->corners[k].y - x[2 * k + 1]));
  }
  return worst;
}

}  // namespace

void print_apriltag_benchmark(int repeats, std::ostream *csv)
{
  if (!fs::is_directory(kBenchmark)) {
    std::cout << "\n(AprilTag benchmark skipped: " << kBenchmark.string() << " not installed)\n";
    return;
  }
  std::cout << "\n**Marker `apriltag` on visp-images-data AprilTag/benchmark** (5 tags per image; decimation 1, "
               "one thread; error = largest corner distance to corners_*.txt)\n\n"
               "| family | tags found 640x480 | max corner err px | median ms 640x480 | tags found 1920x1080 | "
               "median ms 1920x1080 |\n|---|---|---|---|---|---|\n";
  for (const Family &f : kFamilies) {
    AprilTagParams params;
    params.family = f.name;
    AprilTagMarkerDetector detector(params);
    std::cout << "| " << f.name;
    for (const std::string resolution : {"640x480", "1920x1080"}) {
      const cv::Mat image =
          cv::imread((kBenchmark / resolution / (std::string(f.file) + "_" + resolution + ".png")).string(),
                     cv::IMREAD_GRAYSCALE);
      std::vector<DecodedTag> tags;
      std::vector<double> times;
      for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        tags = detector.decode(image);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
      std::cout << " | " << tags.size();
      std::string error_cell;
      if (resolution == "640x480") {
        const double error = worst_corner_error(tags, kBenchmark / resolution / ("corners_" + std::string(f.file) + ".txt"));
        error_cell = error < 0 ? "" : fixed(error, 5);
        std::cout << " | " << (error < 0 ? std::string("tag missing") : fixed(error, 4));
      }
      const double median = percentile(times, 50.0);
      std::cout << " | " << fixed(median, 2);
      if (csv)
        *csv << f.name << ',' << resolution << ',' << tags.size() << ',' << error_cell << ',' << fixed(median, 4)
             << '\n';
    }
    std::cout << " |\n";
  }
}

}  // namespace vservo::bench
