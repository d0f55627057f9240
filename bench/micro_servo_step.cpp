// One image-Jacobian servo-law step (Jacobians, least-norm solve, velocity limiting)
// for 1 and 3 tracked points, at the start configuration.

#include <benchmark/benchmark.h>

#include "robot/ServoLaw.h"
#include "robot/VelocityLimit.h"

namespace {

void BM_ServoLawStep(benchmark::State &state)
{
  const vservo::Pa10Model model = vservo::make_pa10_model();
  const vservo::JointVector q = vservo::pa10_start_configuration();
  std::vector<vservo::PointDisplacement> points = {
      {52, 74, 0.5, 3, -2}, {-195, 321, 0.5, -1.5, 4}, {299, 321, 0.5, 2.5, 1}};
  points.resize(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const vservo::JointVector dq = vservo::image_jacobian_step(model, q, points, 823.0, 1.0);
    const vservo::LimitedStep step = vservo::limit_joint_step(q, dq, 0.05, model.limits, vservo::LimitMode::scale);
    benchmark::DoNotOptimize(step);
  }
  state.SetLabel(std::to_string(state.range(0)) + " point(s)");
}

BENCHMARK(BM_ServoLawStep)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
