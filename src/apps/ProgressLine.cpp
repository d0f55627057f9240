// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/ProgressLine.h"

#include <cstdio>

namespace vservo::cli {

ProgressLine::ProgressLine(std::string label, std::size_t total, std::string unit)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)), start_(std::chrono::steady_clock::now()),
      last_(start_)
{
}

void ProgressLine::update(std::size_t done)
{
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::seconds(2) && !(done == total_ && printed_))
    return;
  last_ = now;
  printed_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (done > 0 && done < total_)
    std::fprintf(stderr, "%s: %zu / %zu %s (%.1f s, about %.0f s to go)\n", label_.c_str(), done, total_,
                 unit_.c_str(), elapsed, elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
  else
    std::fprintf(stderr, "%s: %zu / %zu %s (%.1f s)\n", label_.c_str(), done, total_, unit_.c_str(), elapsed);
}

}  // namespace vservo::cli
