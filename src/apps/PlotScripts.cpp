#include "apps/PlotScripts.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "apps/ShareDirectory.h"

namespace vservo::cli {
namespace {

std::string shell_quoted(const std::string &text)
{
  std::string quoted = "'";
  for (const char c : text)
    quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

bool run_plot_script(const std::string &script, const std::vector<std::string> &args)
{
  std::filesystem::path path;
  try {
    path = share_file("plot/" + script);
  } catch (const std::runtime_error &e) {
    std::cerr << "warning: plot script not run: " << e.what() << "; the CSV results are complete\n";
    return false;
  }
  std::string command = shell_quoted(VSERVO_PYTHON_EXECUTABLE) + " " + shell_quoted(path.string());
  for (const std::string &arg : args)
    command += " " + shell_quoted(arg);
  std::cout.flush();  // keep our lines before the script's in a shared terminal or log
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "warning: plot script " << script << " failed (exit status " << status
              << "); the CSV results are complete\n";
    return false;
  }
  return true;
}

}  // namespace vservo::cli
