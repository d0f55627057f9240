// SPDX-License-Identifier: GPL-2.0-or-later
// One servo-task step (vpServo task on the predicted points, bounded least-squares solve within
// the velocity limits, joint-limit avoidance) on the PA10 at its start configuration, for 1, 3
// and 4 points, with the loop's default 3 task evaluations and with 1 (the classical IBVS step).

#include <benchmark/benchmark.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/ServoController.h>

namespace {

std::vector<vpPoint> plate_ahead(const vpHomogeneousMatrix &world_T_camera, int count)
{
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<vpPoint> points;
  for (int i = 0; i < count; ++i) {
    const vpColVector w = world_T_camera * vpColVector({0.05 * corners[i][0], 0.05 * corners[i][1], 0.5, 1.0});
    points.emplace_back(w[0], w[1], w[2]);
  }
  return points;
}

void BM_ServoTaskStep(benchmark::State &state)
{
  const vservo::Pa10KinematicModel arm;
  const vservo::RobotState at = arm.state_at(vservo::pa10_configuration(vservo::pa10_start_configuration()));
  const int count = static_cast<int>(state.range(0));
  const std::vector<vpPoint> points = plate_ahead(at.world_T_camera, count);
  const vpHomogeneousMatrix moved =
      at.world_T_camera * vpExponentialMap::direct(vpColVector({0.01, -0.005, 0.01, 0.02, -0.01, 0.03}), 1.0);
  vservo::ServoStepOptions options;
  options.iterations = static_cast<int>(state.range(1));
  vservo::ServoController controller(vservo::project_points(points, moved), arm.servo_type(), options);
  for (auto _ : state) {
    const vservo::ServoStep step = controller.step(arm, at, points, 0.047);
    benchmark::DoNotOptimize(step.velocity.data);
  }
  state.SetLabel(std::to_string(count) + " point(s), " + std::to_string(options.iterations) + " task evaluation(s)");
}

BENCHMARK(BM_ServoTaskStep)->Args({1, 3})->Args({3, 3})->Args({4, 3})->Args({4, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
