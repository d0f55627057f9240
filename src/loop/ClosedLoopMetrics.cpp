#include <vservo/loop/ClosedLoopMetrics.h>

#include <algorithm>
#include <cmath>

namespace vservo {

ClosedLoopMetrics::ClosedLoopMetrics(const ClosedLoopSummary &run, double lost_px) : summary_(run), lost_px_(lost_px)
{
}

void ClosedLoopMetrics::add(const ClosedLoopStep &step)
{
  ++steps_;
  summary_.lost_frames += step.found ? 0 : 1;
  if (step.joint_margin < summary_.min_joint_margin) {
    summary_.min_joint_margin = step.joint_margin;
    summary_.min_margin_joint = step.margin_joint;
  }
  summary_.max_err_px = std::max(summary_.max_err_px, step.err_max_px);
  sum_squared_error_ += step.err_max_px * step.err_max_px;
  detect_ms_sum_ += step.detect_ms;
  tau_sum_s_ += step.tau_ms * 1e-3;
  summary_.max_velocity_ratio = std::max(summary_.max_velocity_ratio, step.velocity_ratio);
  if (!step.in_view || !step.found || step.err_max_px > lost_px_)
    summary_.tracked = false;
}

ClosedLoopSummary ClosedLoopMetrics::summary() const
{
  ClosedLoopSummary s = summary_;
  const double n = static_cast<double>(steps_);
  s.rms_err_px = std::sqrt(sum_squared_error_ / n);
  s.mean_detect_ms = detect_ms_sum_ / n;
  s.tau = tau_sum_s_ / n;
  return s;
}

}  // namespace vservo
