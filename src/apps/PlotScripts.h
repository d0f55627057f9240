// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Runs vservo's matplotlib scripts (tools/) with Debian's /usr/bin/python3.

#include <string>
#include <vector>

namespace vservo::cli {

/// Runs plot/<script> of the share directory (ShareDirectory.h) with the arguments and waits
/// for it. The plots are part of the command's results: a missing script, a script that fails
/// or one ended by a signal throws std::runtime_error, so that the output directory is not
/// committed. SIGINT is not ignored while the script runs (as std::system would): Ctrl-C ends
/// the command with it.
void run_plot_script(const std::string &script, const std::vector<std::string> &args);

}  // namespace vservo::cli
