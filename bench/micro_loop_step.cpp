// SPDX-License-Identifier: GPL-2.0-or-later
// One closed-loop step for the colour marker at 1024x768: render (vpImageSimulator, marker
// and background), detect (full frame, the colour detector), servo step with joint-limit
// avoidance and velocity limiting. Measured as run_closed_loop on a one-pose motion: one
// ServoLoop::step on the rendered scene, exactly the loop's code; the first frame is detected
// without tracking (the slower case).
// The render alone is measured too, to split the step's time. Both run with OpenCV's default
// threads, as `vservo servo` does.

#include <benchmark/benchmark.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

namespace {

vservo::MarkerMotion one_pose()
{
  vservo::MarkerMotion motion;
  motion.name = "start";
  motion.world_T_marker.push_back(vservo::marker_start_pose());
  return motion;
}

void BM_ClosedLoopStepColor(benchmark::State &state)
{
  const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::MarkerKind::color);
  vservo::SceneRenderer renderer(vservo::course_camera(), artwork.image, vservo::draw_default_background());
  const auto detector = vservo::make_detector("color");
  const vservo::MarkerMotion motion = one_pose();
  vservo::ClosedLoopOptions options;
  options.camera = vservo::course_camera();
  options.dt = 0.05;
  options.tau = 0.01;
  for (auto _ : state) {
    const vservo::LoopRun run = vservo::run_closed_loop(motion, artwork, renderer, *detector, options);
    benchmark::DoNotOptimize(run);
  }
}

void BM_SceneRender(benchmark::State &state)
{
  const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::MarkerKind::color);
  vservo::SceneRenderer renderer(vservo::course_camera(), artwork.image, vservo::draw_default_background());
  const vpHomogeneousMatrix camera =
      vservo::world_T_camera(vservo::make_pa10_model(), vservo::pa10_start_configuration());
  for (auto _ : state) {
    const cv::Mat view = renderer.render_bgr(camera, vservo::marker_start_pose());
    benchmark::DoNotOptimize(view.data);
  }
}

BENCHMARK(BM_ClosedLoopStepColor)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SceneRender)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
