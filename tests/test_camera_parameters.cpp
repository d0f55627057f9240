// Calibrated cameras: ViSP's camera XML read with its distortion model, the undistorted points
// against ViSP's documented model, the columns `vservo detect --camera-params` adds, the
// marker pose from distorted image points, and the simulated camera of `vservo servo` and
// `vservo track --camera-params`.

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
#include <vservo/camera/Undistortion.h>
#include <vservo/eval/UndistortedPoints.h>
#include <vservo/camera/CameraParameterFile.h>
#include <vservo/io/CsvCells.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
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
  const vpHomogeneousMatrix truth = camera_T_marker(MarkerView{{430, 330}, 0.6, 25, 15, -10}, course_camera().parameters);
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
  const auto ignoring = marker_pose_from_detection(detection, artwork, plate, course_camera().parameters);
  ASSERT_TRUE(ignoring);
  EXPECT_GT((ignoring->getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(), 0.005);
}


// A distortion-free camera unlike the course's: another focal length, an off-centre principal
// point and another image size.
constexpr double kPx = 600, kPy = 600, kU0 = 410, kV0 = 290;
constexpr int kWidth = 800, kHeight = 600;

fs::path pinhole_camera_file(const std::string &name, bool with_size = true)
{
  const fs::path path = test::fresh_directory("vservo_pinhole_xml") / name;
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>sim</name>\n";
  if (with_size)
    out << "    <image_width>" << kWidth << "</image_width>\n    <image_height>" << kHeight << "</image_height>\n";
  out << "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>" << kPx << "</px>\n      <py>"
      << kPy << "</py>\n      <u0>" << kU0 << "</u0>\n      <v0>" << kV0 << "</v0>\n    </model>\n  </camera>\n</root>\n";
  return path;
}

// The first three poses of the project's fast motion: enough for the first frame's targets.
fs::path short_motion()
{
  const fs::path path = test::fresh_directory("vservo_camera_motion") / "short.txt";
  std::ifstream in(std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt");
  std::ofstream out(path);
  std::string line;
  for (int k = 0; k < 3 && std::getline(in, line); ++k)
    out << line << '\n';
  return path;
}

// The pinhole projection written out: u = u0 + px X / Z, v = v0 + py Y / Z, of a point given
// in the marker frame, seen from the PA10's start camera with the marker at the motion's first pose.
cv::Point2d projected(double px, double py, double u0, double v0, const vpColVector &in_marker)
{
  const vpHomogeneousMatrix camera_T_marker = world_T_camera(make_pa10_model(), pa10_start_configuration()).inverse() *
                                              load_motion_file(short_motion()).world_T_marker.front();
  const vpColVector p = camera_T_marker * vpColVector({in_marker[0], in_marker[1], in_marker[2], 1.0});
  return {u0 + px * p[0] / p[2], v0 + py * p[1] / p[2]};
}

std::vector<std::vector<std::string>> csv_rows(const fs::path &path)
{
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);)
    rows.push_back(csv::split_cells(line));
  return rows;
}

// targets.csv's rows: name -> (u, v) desired and exact.
struct TargetRow {
  std::string name;
  cv::Point2d desired, exact;
};

std::vector<TargetRow> targets_of(const fs::path &dir)
{
  const auto rows = csv_rows(dir / "targets.csv");
  EXPECT_FALSE(rows.empty());
  EXPECT_EQ(rows.at(0), (std::vector<std::string>{"point", "u_px", "v_px", "exact_u_px", "exact_v_px"}));
  std::vector<TargetRow> out;
  for (std::size_t r = 1; r < rows.size(); ++r)
    out.push_back({rows[r].at(0), {std::stod(rows[r].at(1)), std::stod(rows[r].at(2))},
                   {std::stod(rows[r].at(3)), std::stod(rows[r].at(4))}});
  return out;
}

TEST(SimulatedCamera, ServoTargetsAreTheFilesProjections)
{
  const fs::path motion = short_motion();
  const fs::path with_file = test::fresh_directory("vservo_servo_camera_file");
  const fs::path course = test::fresh_directory("vservo_servo_camera_course");
  const std::string common = "servo --marker color --motion " + motion.string() + " --dt 0.05 --tau 0.02 --out ";
  const test::CommandResult run =
      test::run_vservo(common + with_file.string() + " --camera-params " + pinhole_camera_file("servo.xml").string() +
                       " --camera-name sim");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const test::CommandResult default_run = test::run_vservo(common + course.string());
  ASSERT_EQ(default_run.exit_code, 0) << default_run.output;

  // The servoed points on the plate (metres, marker frame), as the command reports them.
  const auto plate = csv_rows(with_file / "servo_points.csv");
  const std::vector<TargetRow> targets = targets_of(with_file), course_targets = targets_of(course);
  ASSERT_EQ(targets.size(), 4u);
  ASSERT_EQ(plate.size(), 5u);
  ASSERT_EQ(course_targets.size(), 4u);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    SCOPED_TRACE(targets[i].name);
    ASSERT_EQ(plate[i + 1].at(0), targets[i].name);
    const vpColVector point({std::stod(plate[i + 1][1]), std::stod(plate[i + 1][2]), std::stod(plate[i + 1][3])});
    const cv::Point2d want = projected(kPx, kPy, kU0, kV0, point);
    EXPECT_NEAR(targets[i].exact.x, want.x, 1e-6);
    EXPECT_NEAR(targets[i].exact.y, want.y, 1e-6);
    // The desired features are the first frame's detections of the view rendered by that camera.
    EXPECT_LT(cv::norm(targets[i].desired - want), 0.5);
    const cv::Point2d course_want = projected(823, 823, 512, 384, point);
    EXPECT_NEAR(course_targets[i].exact.x, course_want.x, 1e-6);
    EXPECT_NEAR(course_targets[i].exact.y, course_want.y, 1e-6);
    EXPECT_LT(cv::norm(course_targets[i].desired - course_want), 0.5);
    EXPECT_GT(cv::norm(targets[i].desired - course_targets[i].desired), 20.0) << "the file's camera changes nothing";
  }
}

TEST(SimulatedCamera, TrackTargetsAndErrorsFollowTheFilesIntrinsics)
{
  const fs::path motion = short_motion();
  const fs::path with_file = test::fresh_directory("vservo_track_camera_file");
  const fs::path course = test::fresh_directory("vservo_track_camera_course");
  const std::string common = "track --motion " + motion.string() + " --points 3 --dt 0.05 --out ";
  const test::CommandResult run = test::run_vservo(common + with_file.string() + " --camera-params " +
                                                   pinhole_camera_file("track.xml").string() + " --camera-name sim");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(test::run_vservo(common + course.string()).exit_code, 0);

  // The course's tracked points (marker frame, metres).
  const std::vector<vpColVector> points{vpColVector({0.15, 0.15, 0}), vpColVector({-0.15, 0.15, 0}),
                                        vpColVector({0.15, -0.15, 0})};
  const std::vector<TargetRow> targets = targets_of(with_file), course_targets = targets_of(course);
  ASSERT_EQ(targets.size(), 3u);
  ASSERT_EQ(course_targets.size(), 3u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d want = projected(kPx, kPy, kU0, kV0, points[i]);
    EXPECT_NEAR(targets[i].desired.x, want.x, 1e-6) << targets[i].name;
    EXPECT_NEAR(targets[i].desired.y, want.y, 1e-6) << targets[i].name;
    const cv::Point2d course_want = projected(823, 823, 512, 384, points[i]);
    EXPECT_NEAR(course_targets[i].desired.x, course_want.x, 1e-6);
    EXPECT_NEAR(course_targets[i].desired.y, course_want.y, 1e-6);
  }
  // At step 1 the robot has not moved yet (step 0's error is 0): the error is the marker's
  // motion in normalised coordinates times the focal length.
  const auto steps = csv_rows(with_file / "steps.csv"), course_steps = csv_rows(course / "steps.csv");
  ASSERT_GE(steps.size(), 3u);
  ASSERT_GE(course_steps.size(), 3u);
  const auto column = std::find(steps[0].begin(), steps[0].end(), "err_max_px") - steps[0].begin();
  ASSERT_LT(static_cast<std::size_t>(column), steps[0].size());
  const double err = std::stod(steps[2].at(column)), course_err = std::stod(course_steps[2].at(column));
  ASSERT_GT(course_err, 1.0);
  EXPECT_NEAR(err / course_err, kPx / 823.0, 1e-9);
}

TEST(SimulatedCamera, AFileWithoutImageSizeOrWithOnlyADistortionIsRefusedInOneLine)
{
  const fs::path out = test::fresh_directory("vservo_camera_refused");
  const std::string track = "track --motion " + short_motion().string() + " --points 1 --dt 0.05 --out " + out.string();
  const test::CommandResult no_size =
      test::run_vservo(track + " --camera-name sim --camera-params " + pinhole_camera_file("nosize.xml", false).string());
  EXPECT_EQ(no_size.exit_code, 1) << no_size.output;
  EXPECT_EQ(std::count(no_size.output.begin(), no_size.output.end(), '\n'), 1) << no_size.output;
  EXPECT_NE(no_size.output.find("no image size"), std::string::npos) << no_size.output;

  const fs::path distorted = test::fresh_directory("vservo_camera_distorted") / "distorted.xml";
  std::ofstream(distorted) << "<?xml version=\"1.0\"?>\n<root><camera><name>Camera</name><image_width>1024"
                           << "</image_width><image_height>768</image_height><model><type>perspectiveProjWithDistortion"
                           << "</type><px>823</px><py>823</py><u0>512</u0><v0>384</v0><kud>-0.3</kud><kdu>0.3</kdu>"
                           << "</model></camera></root>\n";
  const test::CommandResult servo =
      test::run_vservo("servo --marker color --motion " + short_motion().string() + " --dt 0.05 --tau 0.02 --out " +
                       out.string() + " --camera-params " + distorted.string());
  EXPECT_EQ(servo.exit_code, 1) << servo.output;
  EXPECT_EQ(std::count(servo.output.begin(), servo.output.end(), '\n'), 1) << servo.output;
  EXPECT_NE(servo.output.find("perspectiveProjWithoutDistortion"), std::string::npos) << servo.output;
}

}  // namespace
}  // namespace vservo
