// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Progress of a long run on stderr: a line every two seconds and one at the end, so that a run
// of minutes is never silent; a run shorter than two seconds prints nothing.

#include <chrono>
#include <cstddef>
#include <string>

namespace vservo::cli {

class ProgressLine {
public:
  /// "LABEL: DONE / TOTAL UNIT (S s, about R s to go)", e.g. "servo: 120 / 500 steps (2.1 s, about
  /// 7 s to go)"; the estimate is the time so far per item times the items left.
  ProgressLine(std::string label, std::size_t total, std::string unit);

  /// Reports that `done` items are finished.
  void update(std::size_t done);

private:
  std::string label_;
  std::size_t total_;
  std::string unit_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool printed_ = false;
};

}  // namespace vservo::cli
