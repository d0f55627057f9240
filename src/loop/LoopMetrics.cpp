// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/LoopMetrics.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vservo {

LoopMetrics::LoopMetrics(const LoopSummary &run, double lost_px, LostRule rule)
    : summary_(run), lost_px_(lost_px), rule_(rule)
{
}

void LoopMetrics::add(const LoopStep &step)
{
  ++steps_;
  summary_.lost_frames += step.found ? 0 : 1;
  summary_.saturated_steps += step.saturated ? 1 : 0;
  if (step.joint_margin < summary_.min_joint_margin) {
    summary_.min_joint_margin = step.joint_margin;
    summary_.min_margin_joint = step.margin_joint;
  }
  without_truth_ = without_truth_ || std::isnan(step.err_max_px);
  if (rule_ == LostRule::watch || step.in_front) {
    summary_.max_err_px = std::max(summary_.max_err_px, step.err_max_px);
    sum_squared_error_ += step.err_max_px * step.err_max_px;
    ++measured_;
    if (step.step >= kSettlingSteps) {
      sum_squared_error_settled_ += step.err_max_px * step.err_max_px;
      ++measured_settled_;
    }
  }
  if (std::isfinite(step.err_after_max_px))
    summary_.max_err_after_px = std::max(summary_.max_err_after_px, step.err_after_max_px);
  detect_ms_sum_ += step.detect_ms;
  tau_sum_s_ += step.tau_ms * 1e-3;
  summary_.max_velocity_ratio = std::max(summary_.max_velocity_ratio, step.velocity_ratio);
  if (rule_ == LostRule::watch && (!step.in_view || !step.found || step.err_max_px > lost_px_))
    summary_.tracked = false;
}

void LoopMetrics::lose(const std::string &reason)
{
  if (summary_.tracked)
    summary_.lost_reason = reason;
  summary_.tracked = false;
}

LoopSummary LoopMetrics::summary() const
{
  LoopSummary s = summary_;
  const double n = static_cast<double>(steps_);
  s.rms_err_px = measured_ ? std::sqrt(sum_squared_error_ / measured_) : 0;
  s.rms_err_px_after_settling = measured_settled_ ? std::sqrt(sum_squared_error_settled_ / measured_settled_)
                                                  : std::numeric_limits<double>::quiet_NaN();
  s.mean_detect_ms = detect_ms_sum_ / n;
  s.tau = tau_sum_s_ / n;
  if (without_truth_)
    s.max_err_px = s.rms_err_px = s.rms_err_px_after_settling = s.max_err_after_px =
        std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace vservo
