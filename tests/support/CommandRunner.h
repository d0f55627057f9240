// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Runs the vservo binary from tests and captures what it prints.

#include <cstdio>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace vservo::test {

struct CommandResult {
  int exit_code;
  std::string output;  ///< stdout and stderr together
};

/// `words` as the null-terminated array of C strings that execve and posix_spawn take; the
/// strings must outlive it.
inline std::vector<char *> c_strings(std::vector<std::string> &words)
{
  std::vector<char *> pointers;
  for (std::string &word : words)
    pointers.push_back(word.data());
  pointers.push_back(nullptr);
  return pointers;
}

/// The vservo binary followed by `args`: its argv.
inline std::vector<std::string> vservo_argv(const std::vector<std::string> &args)
{
  std::vector<std::string> words{VSERVO_VSERVO_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  return words;
}

/// Runs a shell command line; stdin is /dev/null.
inline CommandResult run_command(const std::string &command_line)
{
  const std::string command = command_line + " 2>&1 </dev/null";
  FILE *pipe = ::popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe))
    output += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

/// `environment` goes before the command, e.g. "DISPLAY=:5" or "env -u DISPLAY".
inline CommandResult run_vservo(const std::string &arguments, const std::string &environment = "")
{
  return run_command(environment + " " + VSERVO_VSERVO_BINARY + " " + arguments);
}

}  // namespace vservo::test
