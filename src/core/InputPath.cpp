// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/InputPath.h>

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

namespace vservo {

std::string regular_file_problem(const std::filesystem::path &path)
{
  // stat(2), not std::filesystem::status: the latter folds ELOOP into "not found".
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    if (errno == ELOOP)
      return "a loop of symbolic links";
    if (errno == ENOENT || errno == ENOTDIR)
      return "no such file";
    return std::string("not readable: ") + std::strerror(errno);
  }
  if (S_ISREG(info.st_mode))
    return "";
  if (S_ISDIR(info.st_mode))
    return "a directory";
  if (S_ISFIFO(info.st_mode))
    return "a FIFO (named pipe), not a regular file";
  if (S_ISCHR(info.st_mode))
    return "a character device, not a regular file";
  if (S_ISBLK(info.st_mode))
    return "a block device, not a regular file";
  if (S_ISSOCK(info.st_mode))
    return "a socket, not a regular file";
  return "not a regular file";
}

bool is_character_device(const std::filesystem::path &path)
{
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

}  // namespace vservo
