// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/PlotScripts.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include "apps/ShareDirectory.h"

extern char **environ;

namespace vservo::cli {

void run_plot_script(const std::string &script, const std::vector<std::string> &args)
{
  const std::filesystem::path path = share_file("plot/" + script);
  std::vector<std::string> words{VSERVO_PYTHON_EXECUTABLE, path.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (std::string &word : words)
    argv.push_back(word.data());
  argv.push_back(nullptr);
  std::cout.flush();  // keep our lines before the script's in a shared terminal or log
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (spawned != 0)
    throw std::runtime_error("cannot run the plot script " + script + " with " + VSERVO_PYTHON_EXECUTABLE + ": " +
                             std::strerror(spawned) + "; nothing was replaced");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      throw std::runtime_error("lost the plot script " + script + ": " + std::strerror(errno));
  if (WIFSIGNALED(status))
    throw std::runtime_error("the plot script " + script + " was ended by signal " + std::to_string(WTERMSIG(status)) +
                             " (" + strsignal(WTERMSIG(status)) + "); nothing was replaced");
  if (WEXITSTATUS(status) != 0)
    throw std::runtime_error("the plot script " + script + " failed (exit status " +
                             std::to_string(WEXITSTATUS(status)) + "; its message is above); nothing was "
                             "replaced");
}

}  // namespace vservo::cli
