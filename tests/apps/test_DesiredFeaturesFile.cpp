// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo servo --desired FILE.csv` (apps/DesiredFeaturesFile): the first found row of a
// detections CSV as `vservo detect` writes it, read back to the precision it was written with;
// a missing file, a CSV that is not a detections CSV, one without a found row and points that
// are not the marker seen from the front are one error naming the file.

#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "apps/DesiredFeaturesFile.h"
#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/features/DetectorFactory.h>

namespace vservo {
namespace {

// The CSV vservo detect writes for these records.
std::string detections_csv(const std::vector<DetectionRecord> &records)
{
  std::ostringstream out;
  out << detection_csv_header(false) << '\n';
  for (const DetectionRecord &r : records)
    write_detection_row(out, r);
  return out.str();
}

DetectionRecord colour_marker_record()
{
  const MarkerDetection detection = make_detector("color")->detect(test::colour_marker_frames(1).front());
  EXPECT_TRUE(detection.found);
  return to_detection_record("held.png", detection, 12.5);
}

// The message of the error load_desired_detection throws for `path` (empty when it throws none).
std::string error_for(const std::filesystem::path &path)
{
  try {
    cli::load_desired_detection(path, "color", make_marker_artwork(MarkerKind::color), course_camera().parameters);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(DesiredFeaturesFile, TheFirstFoundRowIsTheDesiredDetection)
{
  const test::ScratchDirectory dir;
  DetectionRecord lost;
  lost.frame = "away.png";
  lost.ms = 3.0;
  const DetectionRecord held = colour_marker_record();
  DetectionRecord later = held;
  later.frame = "later.png";
  later.points[0].x += 5;
  const std::filesystem::path csv = test::write_file(dir / "desired.csv", detections_csv({lost, held, later}));

  const MarkerDetection desired =
      cli::load_desired_detection(csv, "color", make_marker_artwork(MarkerKind::color), course_camera().parameters);
  ASSERT_TRUE(desired.found);
  ASSERT_EQ(desired.points.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(desired.points[i].get_u(), held.points[i].x, 5e-5) << "p" << i + 1;  // written to 4 decimals
    EXPECT_NEAR(desired.points[i].get_v(), held.points[i].y, 5e-5) << "p" << i + 1;
  }
  EXPECT_NEAR(desired.center.get_u(), held.center.x, 5e-5);
  EXPECT_NEAR(desired.center.get_v(), held.center.y, 5e-5);
}

TEST(DesiredFeaturesFile, BadFilesAreOneErrorNamingTheFile)
{
  const test::ScratchDirectory dir;
  const DetectionRecord held = colour_marker_record();

  const std::string missing = error_for(dir / "missing.csv");
  EXPECT_NE(missing.find("missing.csv"), std::string::npos) << missing;

  DetectionRecord lost;
  lost.frame = "away.png";
  lost.ms = 3.0;
  DetectionRecord lost_again = lost;
  lost_again.frame = "away2.png";
  const std::string none_found = error_for(test::write_file(dir / "none.csv", detections_csv({lost, lost_again})));
  EXPECT_NE(none_found.find("none.csv: no row with found = 1 among its 2 rows"), std::string::npos) << none_found;

  // A point short: the strict reader names the file and the line.
  std::string short_row = detections_csv({held});
  short_row.erase(short_row.rfind(','));
  const std::string cells = error_for(test::write_file(dir / "short.csv", short_row));
  EXPECT_NE(cells.find("short.csv:2: expected 15 comma-separated cells"), std::string::npos) << cells;

  // The same points in the mirrored order (p1, p4, p3, p2): the marker's back, which no camera
  // in front of the plate sees.
  DetectionRecord mirrored = held;
  mirrored.points = {held.points[0], held.points[3], held.points[2], held.points[1]};
  const std::string marker = error_for(test::write_file(dir / "mirrored.csv", detections_csv({mirrored})));
  EXPECT_NE(marker.find("mirrored.csv: the points of frame held.png (its first found row) are not the color marker"),
            std::string::npos)
      << marker;

  for (const std::string &message : {missing, none_found, cells, marker})
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

}  // namespace
}  // namespace vservo
