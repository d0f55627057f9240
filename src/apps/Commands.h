// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The vservo subcommands. Each takes its arguments after the command name and
// returns the process exit code; errors are thrown and reported by main.

#include <string>
#include <vector>

namespace vservo::cli {

using Arguments = std::vector<std::string>;

int run_fk(const Arguments &args);
int run_track(const Arguments &args);
int run_sweep(const Arguments &args);
int run_make_motion(const Arguments &args);
int run_detect(const Arguments &args);
int run_eval(const Arguments &args);
int run_texture(const Arguments &args);
int run_synth(const Arguments &args);
int run_sensitivity(const Arguments &args);
int run_servo(const Arguments &args);

}  // namespace vservo::cli
