// SPDX-License-Identifier: GPL-2.0-or-later
#include "LoopViewBench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include <vservo/core/Statistics.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo::bench {
namespace {

/// A view counts as found when every point is within this distance of its exact projection.
constexpr double kFoundWithinPx = 1.0;

struct ViewResult {
  double ms = 0;
  double cpu_ms = 0;  ///< processor time: on a machine shared with other jobs, the wall time is not the cost
  bool found = false;
  double error_px = 0;  ///< largest point error; only when found
};

struct MotionRow {
  std::string motion;
  std::vector<ViewResult> views;
};

std::string fixed(double value, int digits)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// p1..p4 then c of the artwork, where the exact projections are taken.
std::vector<cv::Point2d> artwork_points(const MarkerArtwork &artwork)
{
  std::vector<cv::Point2d> points = artwork.reference_points;
  points.push_back(artwork.center);
  return points;
}

/// Largest distance of the detection's p1..p4 and c to their exact projections.
double point_error(const MarkerDetection &d, const std::vector<cv::Point2d> &art, const Plate &plate,
                   const vpHomogeneousMatrix &camera_T_marker)
{
  double worst = 0;
  for (std::size_t i = 0; i < art.size(); ++i) {
    cv::Point2d exact;
    if (!project_plate_point(course_camera().parameters, camera_T_marker, plate_point(plate, art[i]), exact))
      return std::numeric_limits<double>::infinity();
    const vpImagePoint &p = i < 4 ? d.points[i] : d.center;
    worst = std::max(worst, std::hypot(p.get_u() - exact.x, p.get_v() - exact.y));
  }
  return worst;
}

/// Which views of a motion are timed.
enum class ViewSet {
  follower,     ///< every `every`-th pose, the camera one pose behind an ideal follower
  start_camera  ///< the first kStartCameraPoses poses from the camera at q0 (an arm that does not move)
};
/// As many as measure_detection_time (`--tau auto`) renders.
constexpr std::size_t kStartCameraPoses = 10;

// `tracking`: each view's track() from the answer on the view one pose before it (untimed), as
// the loop calls it; otherwise its full-frame detect().
MotionRow measure_motion(const MarkerMotion &motion, ViewSet set, SceneRenderer &renderer,
                         const MarkerArtwork &artwork, MarkerDetector &detector, int every, int repeats,
                         bool tracking = false)
{
  const vpHomogeneousMatrix start_camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  const vpHomogeneousMatrix marker_T_camera = motion.world_T_marker.front().inverse() * start_camera;
  const std::vector<cv::Point2d> art = artwork_points(artwork);
  const bool follower = set == ViewSet::follower;
  const std::size_t poses =
      follower ? motion.world_T_marker.size() : std::min(kStartCameraPoses, motion.world_T_marker.size());
  MotionRow row{motion.name, {}};
  const auto camera_at = [&](std::size_t k) {
    return follower ? motion.world_T_marker[k == 0 ? 0 : k - 1] * marker_T_camera : start_camera;
  };
  for (std::size_t k = 0; k < poses; k += follower ? static_cast<std::size_t>(every) : 1) {
    const vpHomogeneousMatrix camera = camera_at(k);
    const cv::Mat image = renderer.render_bgr(camera, motion.world_T_marker[k], k);
    const std::size_t before = k == 0 ? 0 : k - 1;
    const MarkerDetection previous =
        tracking ? detector.detect(renderer.render_bgr(camera_at(before), motion.world_T_marker[before], before))
                 : MarkerDetection::not_found();
    std::vector<double> times, cpu_times;
    MarkerDetection detection;
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      detection = tracking ? detector.track(image, previous) : detector.detect(image);
      cpu_times.push_back(1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
      times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    ViewResult view;
    view.ms = percentile(times, 50.0);
    view.cpu_ms = percentile(cpu_times, 50.0);
    if (detection.found && detection.points.size() == 4) {
      view.error_px = point_error(detection, art, renderer.marker_plate(), camera.inverse() * motion.world_T_marker[k]);
      view.found = view.error_px <= kFoundWithinPx;
    }
    row.views.push_back(view);
  }
  return row;
}

void print_row(const std::string &camera, const MotionRow &row)
{
  std::vector<double> times, cpu_times, errors;
  for (const ViewResult &v : row.views) {
    times.push_back(v.ms);
    cpu_times.push_back(v.cpu_ms);
    if (v.found)
      errors.push_back(v.error_px);
  }
  std::cout << "| " << row.motion << " | " << camera << " | " << row.views.size() << " | " << errors.size() << " | "
            << (errors.empty() ? "-" : fixed(*std::max_element(errors.begin(), errors.end()), 3)) << " | "
            << fixed(percentile(times, 50.0), 2) << " | " << fixed(percentile(times, 90.0), 2) << " | "
            << fixed(*std::max_element(times.begin(), times.end()), 2) << " | " << fixed(percentile(cpu_times, 50.0), 2)
            << " | " << fixed(*std::max_element(cpu_times.begin(), cpu_times.end()), 2) << " |\n";
}

// AprilTag on the follower views: full frame, and tracking mode (a region around the last answer,
// quads on an image decimated by the tag's size), which `--tau auto` measures.
void print_apriltag_table(const std::vector<std::filesystem::path> &motions, int every, int repeats)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::apriltag);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const std::unique_ptr<MarkerDetector> detector = make_detector("apriltag");
  std::cout << "\n**Marker `apriltag` (36h11), full-frame detect() and tracking-mode track() on the follower views** "
               "(track() from the answer on the view one pose before; the same columns)\n\n| motion | mode | views | "
               "found | max err px | median ms | p90 ms | max ms | median cpu ms | max cpu ms |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::filesystem::path &file : motions) {
    std::cerr << "vservo_bench: apriltag on the rendered views of " << file.string() << '\n';
    const MarkerMotion motion = load_motion_file(file);
    print_row("full frame", measure_motion(motion, ViewSet::follower, renderer, artwork, *detector, every, repeats));
    print_row("tracking", measure_motion(motion, ViewSet::follower, renderer, artwork, *detector, every, repeats, true));
  }
}

}  // namespace

void print_loop_view_table(const std::vector<std::filesystem::path> &motions, int every, int repeats)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::texture);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const std::unique_ptr<MarkerDetector> detector = make_detector("texture");
  std::cout << "\n**Marker `texture` (Klimt), full-frame detect() on rendered views of each motion** (follower: "
               "poses 0, "
            << every << ", " << 2 * every
            << ", ... from the camera one pose behind an ideal follower, so the plate is seen as in the first frame "
               "(the closed loop's views); q0: the first "
            << kStartCameraPoses
            << " poses from the arm's start camera (the views `--tau auto` renders; on the fast motions the plate "
               "leaves the image); a view's time is the median of "
            << repeats << " runs on one core; found = every point within " << kFoundWithinPx
            << " px of its exact projection)\n\n| motion | camera | views | found | max err px | median ms | p90 ms | "
               "max ms | median cpu ms | max cpu ms |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::filesystem::path &file : motions) {
    std::cerr << "vservo_bench: texture on the rendered views of " << file.string() << '\n';
    const MarkerMotion motion = load_motion_file(file);
    print_row("follower", measure_motion(motion, ViewSet::follower, renderer, artwork, *detector, every, repeats));
    print_row("q0", measure_motion(motion, ViewSet::start_camera, renderer, artwork, *detector, every, repeats));
  }
  print_apriltag_table(motions, every, repeats);
}

}  // namespace vservo::bench
