// The rendered scene fills the camera's view: no pixel is left unpainted in any frame the
// PA10's camera sees while it follows a motion, nor at any view within 52 degrees of the
// background's normal, nor past the background's horizon (its mirror image fills the view there).
// The truth is independent of the renderer's count: the project's background and colour
// marker have no pure black pixel, so a black pixel is one nothing painted.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/loop/TrackingExperiment.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>
#include "support/SharedData.h"

namespace vservo {
namespace {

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

// The frames of a tracking run of each motion (3 points, dt 0.1 s: the arm follows every
// motion of the project and the course): frame k shows the marker at pose k from the camera
// where the arm's step k - 1 left it, the last frame the camera after the last step.
void expect_every_frame_filled(const std::vector<std::filesystem::path> &files)
{
  ASSERT_FALSE(files.empty());
  const Pa10Model model = make_pa10_model();
  SceneRenderer renderer(course_camera(), draw_color_marker(), draw_default_background());
  for (const std::filesystem::path &file : files) {
    const MarkerMotion motion = load_motion_file(file);
    TrackingOptions options;
    options.camera = course_camera();
    options.points = 3;
    options.dt = 0.1;
    const TrackingRun run = run_tracking(motion, options);
    ASSERT_EQ(run.steps.size(), motion.world_T_marker.size())
        << file << ": the arm lost the marker at step " << run.steps.size() - 1 << "; later poses are not tested";
    int frames = 0, unpainted_frames = 0, black_frames = 0, worst_step = -1, worst_px = 0;
    JointVector q = pa10_start_configuration();
    for (std::size_t k = 0; k <= run.steps.size(); ++k) {
      const std::size_t pose = std::min(k, motion.world_T_marker.size() - 1);
      const cv::Mat view = renderer.render_bgr(world_T_camera(model, q), motion.world_T_marker[pose]);
      const int unpainted = renderer.unpainted_pixels(), black = black_pixels(view);
      ++frames;
      unpainted_frames += unpainted > 0 ? 1 : 0;
      black_frames += black > 0 ? 1 : 0;
      if (std::max(unpainted, black) > worst_px) {
        worst_px = std::max(unpainted, black);
        worst_step = static_cast<int>(k);
      }
      if (k < run.steps.size())
        q = run.steps[k].q;
    }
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
