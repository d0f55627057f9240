// SPDX-License-Identifier: GPL-2.0-or-later
// vservo: the command line of the visual-servoing toolkit. One subcommand per job.

#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/Commands.h"
#include "apps/CsvReference.h"
#include "apps/ShareDirectory.h"
#include <vservo/Version.h>
#include <vservo/core/TextWrap.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/InterruptRequest.h>

namespace {

struct Command {
  const char *name;
  const char *summary;
  int (*run)(const vservo::cli::Arguments &);
};

const std::vector<Command> &commands()
{
  static const std::vector<Command> table{
      {"fk", "print the camera pose in world for seven joint angles", vservo::cli::run_fk},
      {"track", "image-Jacobian tracking of marker points along a motion file", vservo::cli::run_track},
      {"sweep", "tracking error against the time step dt, for several motions and point sets",
       vservo::cli::run_sweep},
      {"make-motion", "write the project's own marker motion files", vservo::cli::run_make_motion},
      {"detect", "run a marker detector on images, directories or videos; one CSV row per frame",
       vservo::cli::run_detect},
      {"eval", "compare detections with a ground-truth CSV: success rate, point errors, runtime", vservo::cli::run_eval},
      {"texture", "write a marker's artwork (or the default background) as an image", vservo::cli::run_texture},
      {"synth", "render a synthetic marker sequence from a spec, with its exact ground truth", vservo::cli::run_synth},
      {"sensitivity", "detector success, error and runtime against one factor at a time, rendered with exact truth",
       vservo::cli::run_sensitivity},
      {"servo", "closed-loop visual servoing in simulation: render, detect, servo", vservo::cli::run_servo},
  };
  return table;
}

void print_usage(std::ostream &out)
{
  out << "usage: vservo COMMAND [OPTIONS]   (vservo COMMAND --help for its options)\n"
      << "       vservo --version   print vservo's version\n"
      << "       vservo --data-dir  print where the shipped configs, motions and specs are\n"
      << "       vservo --csv-columns  print every column of every CSV the commands write\n\ncommands:\n";
  constexpr std::size_t kSummaryColumn = 16;
  const std::size_t width = vservo::help_width();
  for (const Command &command : commands()) {
    std::string name = std::string("  ") + command.name;
    name.resize(kSummaryColumn, ' ');
    out << name << vservo::wrap_words(vservo::split_words(command.summary), width, kSummaryColumn, kSummaryColumn)
        << '\n';
  }
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--data-dir") {
    try {
      std::cout << vservo::cli::share_directory().string() << '\n';
      return 0;
    } catch (const std::exception &e) {
      std::cerr << "vservo: error: " << e.what() << '\n';
      return 1;
    }
  }
  if (name == "--csv-columns") {
    vservo::cli::write_csv_reference(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "vservo " << VSERVO_VERSION_STRING << '\n';
    return 0;
  }
  const vservo::cli::Arguments args(argv + 2, argv + argc);
  for (const Command &command : commands()) {
    if (name != command.name)
      continue;
    try {
      return command.run(args);
    } catch (const vservo::cli::UsageError &e) {
      std::cerr << "vservo " << e.what() << '\n';
      return 2;
    } catch (const vservo::Interrupted &e) {
      std::cerr << "vservo " << name << ": " << e.what() << '\n';
      return 128 + SIGINT;  // as a shell reports a command ended by Ctrl-C
    } catch (const std::exception &e) {
      std::cerr << "vservo " << name << ": error: " << e.what() << '\n';
      return 1;
    }
  }
  std::cerr << "vservo: unknown command '" << name << "'; commands:";
  for (const Command &command : commands())
    std::cerr << ' ' << command.name;
  std::cerr << '\n';
  return 2;
}
