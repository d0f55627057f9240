// SPDX-License-Identifier: GPL-2.0-or-later
// The renderer puts the marker where the exact projection says. Checked against
// render-independent truth: the exact centroid of each projected disc (integrated through
// the homography), AprilTag corners found by ViSP's detector, and the colour detector.
//
// The rendered scene fills the camera's view: no pixel is left unpainted in any frame the
// PA10's camera sees while the servo loop follows a motion, nor at any view within 52 degrees of the
// background's normal, nor past the background's horizon (its mirror image fills the view there).
// The truth is independent of the renderer's count: the project's background and colour
// marker have no pure black pixel, so a black pixel is one nothing painted.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <visp3/robot/vpImageSimulator.h>

#include "support/SharedData.h"
#include "support/StartCameraViews.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/core/Homography.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

using test::start_camera;
using test::test_marker_poses;

// Every test pose shows the whole plate, so every reference point is visible.
void expect_plate_in_view(const cv::Matx33d &H, const cv::Size &artwork)
{
  for (const cv::Point2d corner : {cv::Point2d(-0.5, -0.5), cv::Point2d(artwork.width - 0.5, -0.5),
                                   cv::Point2d(artwork.width - 0.5, artwork.height - 0.5),
                                   cv::Point2d(-0.5, artwork.height - 0.5)}) {
    const cv::Vec3d q = H * cv::Vec3d(corner.x, corner.y, 1.0);
    ASSERT_TRUE(inside_image(course_camera().image_size, q[0] / q[2], q[1] / q[2])) << "test pose leaves the view: plate corner at " << q[0] / q[2] << ", " << q[1] / q[2];
  }
}

// Image radius of a disc of radius r artwork pixels at artwork point c (upper bound).
double projected_radius(const cv::Matx33d &H, const cv::Point2d &c, double r)
{
  double radius = 0;
  const cv::Vec3d centre = H * cv::Vec3d(c.x, c.y, 1.0);
  for (int k = 0; k < 16; ++k) {
    const double phi = k * CV_PI / 8;
    const cv::Vec3d q = H * cv::Vec3d(c.x + r * std::cos(phi), c.y + r * std::sin(phi), 1.0);
    radius = std::max(radius, std::hypot(q[0] / q[2] - centre[0] / centre[2], q[1] / q[2] - centre[1] / centre[2]));
  }
  return radius;
}

// The exact image-area centroid of the disc (centre c, radius r, artwork pixels) mapped by
// H: integral of H(p) |det dH/dp| over the disc, by the midpoint rule on a fine polar grid.
cv::Point2d projected_disc_centroid(const cv::Matx33d &H, const cv::Point2d &c, double r)
{
  constexpr int radial = 200, angular = 720;
  cv::Point2d sum(0, 0);
  double area = 0;
  for (int i = 0; i < radial; ++i) {
    const double rho = (i + 0.5) * r / radial;
    for (int k = 0; k < angular; ++k) {
      const double phi = (k + 0.5) * 2 * CV_PI / angular;
      const cv::Point2d p(c.x + rho * std::cos(phi), c.y + rho * std::sin(phi));
      const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
      // |det| of the homography's Jacobian at p: det(H) / w^3.
      const double weight = std::abs(cv::determinant(H)) / std::pow(q[2], 3) * rho;
      sum += weight * cv::Point2d(q[0] / q[2], q[1] / q[2]);
      area += weight;
    }
  }
  return sum / area;
}

// Coverage-weighted centroid of the pixels of one disc colour, near `seed`.
cv::Point2d rendered_disc_centroid(const cv::Mat &bgr, bool red, const cv::Point2d &seed, double search_radius)
{
  cv::Point2d sum(0, 0);
  double total = 0;
  for (int y = std::max(0, int(seed.y - search_radius)); y < std::min(bgr.rows, int(seed.y + search_radius)); ++y) {
    for (int x = std::max(0, int(seed.x - search_radius)); x < std::min(bgr.cols, int(seed.x + search_radius));
         ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      // The plate is pure green, discs pure red/blue: a plate/disc pixel is a mix of the two
      // (disc + green = 255, third channel 0) whose disc channel is the coverage. Anything
      // else is background.
      const int disc = red ? p[2] : p[0], other = red ? p[0] : p[2];
      if (other > 20 || std::abs(disc + p[1] - 255) > 20)
        continue;
      const double coverage = disc / 255.0;
      sum += coverage * cv::Point2d(x, y);
      total += coverage;
    }
  }
  return total > 0 ? sum / total : cv::Point2d(-1, -1);
}

TEST(SceneRenderer, BackgroundFillsTheStartView)
{
  SceneRenderer renderer(course_camera(), draw_color_marker(), draw_default_background());
  const cv::Mat view = renderer.render_bgr(start_camera(), marker_start_pose());
  ASSERT_EQ(view.cols, course_camera().image_size.width);
  ASSERT_EQ(view.rows, course_camera().image_size.height);
  cv::Mat grey;
  cv::cvtColor(view, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey == 0), 0) << "pixels not covered by the background plane";
}

// The marker's pixels as vpImageSimulator's bilinear lookup on the artwork itself draws them
// (alpha 0 where it draws nothing), in the view's size.
cv::Mat bilinear_marker_rgba(const MarkerArtwork &artwork, const vpHomogeneousMatrix &camera_T_marker)
{
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  std::array<vpColVector, 4> corners = simulator_corners(plate);
  vpImageSimulator simulator(vpImageSimulator::COLORED);
  simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  simulator.init(artwork.image, corners.data());
  simulator.setCameraPosition(camera_T_marker);
  vpImage<vpRGBa> canvas(course_camera().image_size.height + 1, course_camera().image_size.width + 1, vpRGBa(0, 0, 0, 0));
  simulator.getImage(canvas, course_camera().parameters);
  const cv::Mat rgba(course_camera().image_size.height + 1, course_camera().image_size.width + 1, CV_8UC4, canvas.bitmap);
  return rgba(cv::Rect(0, 0, course_camera().image_size.width, course_camera().image_size.height)).clone();
}

// The renderer's shortcuts (background skipped under the marker, the marker's nearest-texel
// lookup on a finer artwork) change no background pixel, and marker pixels only at sharp
// edges, by a fraction of a full step (the sampling position is off by up to half a pre-sampled
// texel, 1/32 artwork pixel).
TEST(SceneRenderer, ViewIsTheBackgroundWithTheBilinearMarkerOnIt)
{
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  const vpHomogeneousMatrix out_of_sight = marker_start_pose() * pose_from_xyz_rpy({5.0, 0, 0, 0, 0, 0});
  for (const MarkerKind kind : {MarkerKind::color, MarkerKind::thinline}) {
    const MarkerArtwork artwork = make_marker_artwork(kind);
    SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
    const cv::Mat background = renderer.render_bgr(start_camera(), out_of_sight);
    for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
      const cv::Mat view = renderer.render_bgr(start_camera(), marker);
      const cv::Mat reference_rgba = bilinear_marker_rgba(artwork, camera_T_world * marker);
      cv::Mat alpha, reference;
      cv::extractChannel(reference_rgba, alpha, 3);
      const cv::Mat on_marker = alpha != 0;
      cv::cvtColor(reference_rgba, reference, cv::COLOR_RGBA2BGR);
      reference.setTo(0, ~on_marker);
      cv::Mat expected = background.clone();
      expected.setTo(0, on_marker);
      expected += reference;
      cv::Mat difference;
      cv::absdiff(view, expected, difference);
      cv::Mat off_marker_difference = difference.clone();
      off_marker_difference.setTo(0, on_marker);
      EXPECT_EQ(cv::norm(off_marker_difference, cv::NORM_INF), 0.0) << marker_kind_name(kind) << ": background changed";
      EXPECT_LE(cv::norm(difference, cv::NORM_INF), 32.0) << marker_kind_name(kind);
      EXPECT_LT(cv::mean(difference, on_marker)[0], 0.5) << marker_kind_name(kind) << ": mean over the marker";
    }
  }
}

// vpImageSimulator draws nothing of a plate seen from behind: the view is the background.
TEST(SceneRenderer, MarkerTurnedAwayLeavesTheBackground)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const cv::Mat background =
      renderer.render_bgr(start_camera(), marker_start_pose() * pose_from_xyz_rpy({5.0, 0, 0, 0, 0, 0}));
  const cv::Mat turned_away =
      renderer.render_bgr(start_camera(), marker_start_pose() * pose_from_xyz_rpy({0, 0, 0, 0, deg_to_rad(180), 0}));
  EXPECT_EQ(cv::norm(turned_away, background, cv::NORM_INF), 0.0);
}

TEST(SceneRenderer, DiscCentroidsMatchTheExactProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const cv::Mat view = renderer.render_bgr(start_camera(), marker);
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    expect_plate_in_view(H, renderer.marker_plate().artwork_size);
    for (std::size_t k = 0; k < artwork.reference_points.size(); ++k) {
      const cv::Point2d &centre = artwork.reference_points[k];
      const cv::Point2d truth = projected_disc_centroid(H, centre, color_marker::kDiscRadius);
      // Discs are 105 artwork px apart: a window 1.2 radii wide holds one disc only.
      const cv::Point2d seen =
          rendered_disc_centroid(view, k == 0, apply_homography(H, centre), 1.2 * projected_radius(H, centre, color_marker::kDiscRadius));
      EXPECT_LT(cv::norm(seen - truth), 0.1) << "disc " << k + 1 << " seen at " << seen << ", exact " << truth;
    }
  }
}

TEST(SceneRenderer, AprilTagCornersFoundWhereTheExactProjectionSays)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::apriltag);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  detector.setAprilTagQuadDecimate(1);
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    vpImage<vpRGBa> view;
    renderer.render(start_camera(), marker, view);
    vpImage<unsigned char> grey;
    vpImageConvert::convert(view, grey);
    ASSERT_TRUE(detector.detect(grey));
    ASSERT_EQ(detector.getNbObjects(), 1u);
    const std::vector<vpImagePoint> corners = detector.getPolygon(0);
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    expect_plate_in_view(H, renderer.marker_plate().artwork_size);
    for (const cv::Point2d &a : artwork.reference_points) {
      const cv::Point2d exact = apply_homography(H, a);
      cv::Point2d nearest(1e9, 1e9);
      for (const vpImagePoint &c : corners) {
        // The AprilTag library puts pixel centres at +0.5 (the top-left pixel spans 0..1);
        // the project's convention has them at integers.
        const cv::Point2d offset = cv::Point2d(c.get_u() - 0.5, c.get_v() - 0.5) - exact;
        if (cv::norm(offset) < cv::norm(nearest))
          nearest = offset;
      }
      EXPECT_LT(cv::norm(nearest), 0.5) << "tag corner at artwork " << a << " off by " << nearest;
    }
  }
}

TEST(SceneRenderer, ColorDetectorFindsRenderedDiscsAtTheExactProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("color");
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const MarkerDetection found = detector->detect(renderer.render_bgr(start_camera(), marker));
    ASSERT_TRUE(found.found);
    ASSERT_EQ(found.points.size(), artwork.reference_points.size());
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    for (std::size_t k = 0; k < artwork.reference_points.size(); ++k) {
      const cv::Point2d exact = apply_homography(H, artwork.reference_points[k]);
      const cv::Point2d seen(found.points[k].get_u(), found.points[k].get_v());
      EXPECT_LT(cv::norm(seen - exact), 0.5) << "p" << k + 1 << " detected at " << seen << ", exact " << exact;
    }
  }
}

int black_pixels(const cv::Mat &bgr)
{
  cv::Mat black;
  cv::inRange(bgr, cv::Scalar::all(0), cv::Scalar::all(0), black);
  return cv::countNonZero(black);
}

// Every *.txt of `folder`, sorted: motion files added there are tested too.
std::vector<std::filesystem::path> motion_files(const std::filesystem::path &folder)
{
  std::vector<std::filesystem::path> files;
  for (const auto &entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".txt")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The frames the servo loop renders on each motion (the colour marker, the loop's defaults):
// frame k shows the marker at pose k from where the arm's step k - 1 left the camera.
void expect_every_frame_filled(const std::vector<std::filesystem::path> &files)
{
  ASSERT_FALSE(files.empty());
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("color");
  for (const std::filesystem::path &file : files) {
    const MarkerMotion motion = load_motion_file(file);
    ClosedLoopOptions options;
    options.camera = course_camera();
    int frames = 0, unpainted_frames = 0, black_frames = 0, worst_step = -1, worst_px = 0;
    const auto count = [&](const LoopFrame &frame) {
      const int unpainted = frame.record.unpainted_px, black = black_pixels(frame.image);
      ++frames;
      unpainted_frames += unpainted > 0 ? 1 : 0;
      black_frames += black > 0 ? 1 : 0;
      if (std::max(unpainted, black) > worst_px) {
        worst_px = std::max(unpainted, black);
        worst_step = frame.step;
      }
    };
    run_closed_loop(motion, artwork, renderer, *detector, options, count);
    ASSERT_EQ(frames, static_cast<int>(motion.world_T_marker.size())) << file << ": one rendered frame per pose";
    EXPECT_EQ(unpainted_frames, 0) << file << ": " << unpainted_frames << " of " << frames
                                   << " frames with unpainted pixels reported, worst step " << worst_step << " ("
                                   << worst_px << " px)";
    EXPECT_EQ(black_frames, 0) << file << ": " << black_frames << " of " << frames
                               << " frames with black pixels, worst step " << worst_step << " (" << worst_px << " px)";
  }
}

TEST(SceneCoverage, EveryFrameOfTheProjectsMotionsIsFilled)
{
  expect_every_frame_filled(motion_files(test::source_dir() / "data" / "motions"));
}

TEST(SceneCoverage, EveryFrameOfTheCoursesMotionsIsFilled)
{
  VSERVO_REQUIRE_SHARED("motions");
  expect_every_frame_filled(motion_files(test::shared_data_dir() / "motions"));
}

// A camera at `height` metres in front of the background plane, looking along the plane's
// normal (towards it) and then turned by `turn` (in its own frame).
vpHomogeneousMatrix camera_over_background(double height, const vpHomogeneousMatrix &turn)
{
  const vpHomogeneousMatrix facing = pose_from_xyz_rpy({0, 0, height, 0, 0, deg_to_rad(180)});
  return background_pose() * facing * turn;
}

// The marker 1 m in front of the camera showing its back: vpImageSimulator culls it, the
// renderer fills the pixels it left with the background.
vpHomogeneousMatrix turned_away(const vpHomogeneousMatrix &world_T_camera)
{
  return world_T_camera * pose_from_xyz_rpy({0, 0, 1.0, 0, 0, 0});
}

// The plane is unbounded: a view whose rays all meet it is filled, at any distance. The image
// diagonal's half-angle is atan(640 / 823) = 37.9 degrees, so a camera turned 52 degrees from
// the normal towards a corner still sees the plane there (at 89.9 degrees).
TEST(SceneCoverage, ViewsWithin52DegreesOfTheNormalAreFilled)
{
  SceneRenderer renderer(course_camera(), draw_color_marker(), draw_default_background());
  const double corner_direction = std::atan2(384.0, 512.0);
  for (const double height : {0.5, 2.0, 20.0}) {
    for (const double tilt_deg : {0.0, 30.0, 52.0}) {
      for (const double sign : {-1.0, 1.0}) {
        // Turning about the image axis perpendicular to the diagonal moves the view towards a corner.
        const double tilt = sign * deg_to_rad(tilt_deg);
        const vpHomogeneousMatrix turn = pose_from_xyz_rpy({0, 0, 0, corner_direction, 0, 0}) *
                                         pose_from_xyz_rpy({0, 0, 0, 0, tilt, 0}) *
                                         pose_from_xyz_rpy({0, 0, 0, -corner_direction, 0, 0});
        const vpHomogeneousMatrix camera = camera_over_background(height, turn);
        const cv::Mat view = renderer.render_bgr(camera, turned_away(camera));
        EXPECT_EQ(renderer.unpainted_pixels(), 0) << "height " << height << " m, tilt " << sign * tilt_deg;
        EXPECT_EQ(black_pixels(view), 0) << "height " << height << " m, tilt " << sign * tilt_deg;
      }
    }
  }
}

// Looking past the plane's horizon the view continues as the wall's mirror image in the
// horizon line: nothing unpainted, nothing black. A camera with its axis parallel to the plane,
// turned away from it by theta about its x axis, sees the horizon at row v0 + f tan(theta); with
// theta = 0 the horizon is the principal row v0 = 384, and the ray of row v0 - k is the mirror
// image of that of row v0 + k, so the two rows show the same texels.
TEST(SceneCoverage, PastTheHorizonTheWallsMirrorImageFillsTheView)
{
  SceneRenderer renderer(course_camera(), draw_color_marker(), draw_default_background());
  // Axis along the plane, image rows (down) towards it.
  const vpHomogeneousMatrix along = pose_from_xyz_rpy({0, 0, 0, 0, 0, deg_to_rad(90)});
  for (const double horizon_row : {100.5, 384.0, 467.5, 700.5}) {
    const double theta = std::atan((horizon_row - course_camera().image_size.height / 2.0) / course_camera().parameters.get_px());
    const vpHomogeneousMatrix camera =
        camera_over_background(1.5, along * pose_from_xyz_rpy({0, 0, 0, 0, 0, theta}));
    const cv::Mat view = renderer.render_bgr(camera, turned_away(camera));
    EXPECT_EQ(renderer.unpainted_pixels(), 0) << "horizon at row " << horizon_row;
    EXPECT_EQ(black_pixels(view), 0) << "horizon at row " << horizon_row;
    if (horizon_row != 384.0)
      continue;
    double worst = 0;
    for (int k = 1; k < 384; ++k) {
      cv::Mat difference;
      cv::absdiff(view.row(384 - k), view.row(384 + k), difference);
      double row_max = 0;
      cv::minMaxLoc(difference.reshape(1), nullptr, &row_max);
      worst = std::max(worst, row_max);
    }
    EXPECT_LE(worst, 2.0) << "rows mirrored about the horizon differ by up to " << worst << " grey levels";
  }
}

}  // namespace
}  // namespace vservo
