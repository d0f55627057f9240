// Calibrated cameras: ViSP's camera XML read with its distortion model, the undistorted points
// against ViSP's documented model, the columns `vservo detect --camera-params` adds, and the
// marker pose from distorted image points.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpMeterPixelConversion.h>

#include "LiveTestSupport.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/UndistortedPoints.h>
#include <vservo/io/CameraParameterFile.h>
#include <vservo/io/CsvCells.h>
#include <vservo/loop/MarkerPose.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/Scene.h>
#include <vservo/synth/SyntheticView.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

// A strong barrel distortion, so that the undistorted points move by pixels at the marker;
// kdu is close to kud's inverse over the marker's part of the image.
constexpr double kKud = -0.35, kKdu = 0.37;

/// A camera file as ViSP's calibration writes it: both models of one camera.
fs::path camera_file(const std::string &name, unsigned width = 1024, unsigned height = 768)
{
  const fs::path path = test::fresh_directory("vservo_camera_xml") / name;
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>Camera</name>\n"
                      << "    <image_width>" << width << "</image_width>\n    <image_height>" << height
                      << "</image_height>\n"
                      << "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>800</px>\n"
                      << "      <py>805</py>\n      <u0>515</u0>\n      <v0>380</v0>\n    </model>\n"
                      << "    <model>\n      <type>perspectiveProjWithDistortion</type>\n      <px>823</px>\n"
                      << "      <py>823</py>\n      <u0>512</u0>\n      <v0>384</v0>\n      <kud>" << kKud
                      << "</kud>\n      <kdu>" << kKdu << "</kdu>\n    </model>\n  </camera>\n</root>\n";
  return path;
}

/// ViSP's documented model (vpCameraParameters): x = (u - u0)(1 + kdu r^2) / px, back to the
/// pixels of the camera without distortion, written out independently of ViSP's code.
cv::Point2d expected_undistorted(const cv::Point2d &p)
{
  const double dx = (p.x - 512) / 823, dy = (p.y - 384) / 823;
  const double factor = 1 + kKdu * (dx * dx + dy * dy);
  return {512 + (p.x - 512) * factor, 384 + (p.y - 384) * factor};
}

TEST(CameraParameterFile, ReadsTheModelWithDistortionAndTheImageSize)
{
  const CameraCalibration c = load_camera_parameters(camera_file("both.xml"));
  EXPECT_EQ(c.camera.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
  EXPECT_DOUBLE_EQ(c.camera.get_px(), 823);
  EXPECT_DOUBLE_EQ(c.camera.get_v0(), 384);
  EXPECT_DOUBLE_EQ(c.camera.get_kud(), kKud);
  EXPECT_DOUBLE_EQ(c.camera.get_kdu(), kKdu);
  EXPECT_EQ(c.name, "Camera");
  EXPECT_EQ(c.width, 1024u);
  EXPECT_EQ(c.height, 768u);
  EXPECT_NO_THROW(check_calibrated_size(c, {1024, 768}, "f.png"));
  EXPECT_THROW(check_calibrated_size(c, {640, 480}, "f.png"), std::runtime_error);
}

TEST(CameraParameterFile, WithoutADistortionModelTheOtherIsUsed)
{
  const fs::path path = test::fresh_directory("vservo_camera_xml_plain") / "plain.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root><camera><name>webcam</name><model>"
                      << "<type>perspectiveProjWithoutDistortion</type><px>600</px><py>601</py><u0>320</u0>"
                      << "<v0>240</v0></model></camera></root>\n";
  const CameraCalibration c = load_camera_parameters(path, "webcam");
  EXPECT_EQ(c.camera.get_projModel(), vpCameraParameters::perspectiveProjWithoutDistortion);
  EXPECT_DOUBLE_EQ(c.camera.get_py(), 601);
  EXPECT_EQ(c.width, 0u);
  EXPECT_NO_THROW(check_calibrated_size(c, {1280, 720}, "f.png"));
  EXPECT_EQ(undistorted_pixel(c.camera, {10.25, 700.5}), cv::Point2d(10.25, 700.5));
}

TEST(CameraParameterFile, ErrorsNameTheFileAndTheCamera)
{
  const fs::path path = camera_file("named.xml");
  try {
    load_camera_parameters(path, "Other");
    FAIL() << "expected an error";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'Other'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_camera_parameters(path.parent_path() / "missing.xml"), std::runtime_error);
  const fs::path junk = path.parent_path() / "junk.xml";
  std::ofstream(junk) << "not xml";
  EXPECT_THROW(load_camera_parameters(junk), std::runtime_error);
}

TEST(UndistortedPoints, FollowViSPsDistortionModel)
{
  const vpCameraParameters camera = load_camera_parameters(camera_file("model.xml")).camera;
  for (const cv::Point2d p : {cv::Point2d(512, 384), cv::Point2d(100.5, 50.25), cv::Point2d(1000, 700)}) {
    const cv::Point2d got = undistorted_pixel(camera, p), want = expected_undistorted(p);
    EXPECT_NEAR(got.x, want.x, 1e-9) << p;
    EXPECT_NEAR(got.y, want.y, 1e-9) << p;
  }
}

TEST(UndistortedPoints, DetectWritesThemAfterTheRawColumnsAndEvalReadsTheFile)
{
  const fs::path dir = test::fresh_directory("vservo_camera_params_frames");
  const std::vector<cv::Mat> frames = test::colour_marker_frames(2);
  for (std::size_t k = 0; k < frames.size(); ++k)
    cv::imwrite((dir / ("f" + std::to_string(k) + ".png")).string(), frames[k]);
  const fs::path csv = test::fresh_directory("vservo_camera_params_out") / "d.csv";
  const test::CommandResult run =
      test::run_vservo("detect --marker color --camera-params " + camera_file("detect.xml").string() + " --out " +
                       csv.string() + " " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, std::string(kDetectionHeader) + "," + kUndistortedHeader);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    const std::vector<std::string> cells = csv::split_cells(line);
    ASSERT_EQ(cells.size(), 23u) << line;
    ASSERT_EQ(cells[1], "1") << line;
    double largest_shift = 0;
    for (int k = 0; k < 5; ++k) {
      const cv::Point2d raw(std::stod(cells[3 + 2 * k]), std::stod(cells[4 + 2 * k]));
      const cv::Point2d undistorted(std::stod(cells[13 + 2 * k]), std::stod(cells[14 + 2 * k]));
      const cv::Point2d want = expected_undistorted(raw);
      // The raw cells are rounded to 1e-4 px before the model is applied here.
      EXPECT_NEAR(undistorted.x, want.x, 1e-3) << line;
      EXPECT_NEAR(undistorted.y, want.y, 1e-3) << line;
      largest_shift = std::max(largest_shift, cv::norm(undistorted - raw));
    }
    EXPECT_GT(largest_shift, 1.0) << "the distortion moves the corner points by pixels: " << line;
  }
  EXPECT_EQ(rows, 2);
  const std::vector<DetectionRecord> records = load_detections(csv);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].frame, "f0.png");

  // A calibration for another image size is refused, in one line.
  const test::CommandResult other =
      test::run_vservo("detect --marker color --camera-params " + camera_file("vga.xml", 640, 480).string() +
                       " --out " + csv.string() + " " + dir.string());
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_EQ(std::count(other.output.begin(), other.output.end(), '\n'), 1) << other.output;
  EXPECT_NE(other.output.find("640 x 480"), std::string::npos) << other.output;
}

TEST(UndistortedPoints, TheMarkerPoseComesBackFromDistortedPoints)
{
  const vpCameraParameters distorted = load_camera_parameters(camera_file("pose.xml")).camera;
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(kArtworkSizePx, kArtworkSizePx)};
  const vpHomogeneousMatrix truth = camera_T_marker(MarkerView{{430, 330}, 0.6, 25, 15, -10}, scene_camera());
  // The points where the distorted camera sees the plate's reference points (ViSP's kud model).
  MarkerDetection detection;
  detection.found = true;
  for (const cv::Point2d &a : artwork.reference_points) {
    const vpColVector on_plate = plate_point(plate, a);
    vpColVector homogeneous(4, 1.0);
    for (unsigned k = 0; k < 3; ++k)
      homogeneous[k] = on_plate[k];
    const vpColVector p = truth * homogeneous;
    vpImagePoint ip;
    vpMeterPixelConversion::convertPoint(distorted, p[0] / p[2], p[1] / p[2], ip);
    detection.points.push_back(ip);
  }
  // kud and kdu are each other's inverse only approximately: a fraction of a millimetre is left.
  const auto pose = marker_pose_from_detection(detection, artwork, plate, distorted);
  ASSERT_TRUE(pose);
  EXPECT_LT((pose->getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(), 0.0005);
  const auto ignoring = marker_pose_from_detection(detection, artwork, plate, scene_camera());
  ASSERT_TRUE(ignoring);
  EXPECT_GT((ignoring->getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(), 0.005);
}

}  // namespace
}  // namespace vservo
