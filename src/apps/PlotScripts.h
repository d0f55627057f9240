#pragma once
// Runs vservo's matplotlib scripts (tools/) with Debian's /usr/bin/python3.

#include <string>
#include <vector>

namespace vservo::cli {

/// Runs tools/<script> of the share directory (ShareDirectory.h) with the arguments. A missing
/// or failing plot is reported on stderr but does not fail the command: the CSVs, the real
/// results, are already written.
/// Returns true when the script succeeded.
bool run_plot_script(const std::string &script, const std::vector<std::string> &args);

}  // namespace vservo::cli
