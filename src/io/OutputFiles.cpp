// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/OutputFiles.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <locale>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <unistd.h>

#include <vservo/core/TextInput.h>
#include <vservo/io/InterruptRequest.h>
#include <vservo/io/TaggedImage.h>

namespace vservo {
namespace fs = std::filesystem;
namespace {

std::string first_line(const fs::path &path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line(4096, '\0');
  in.read(line.data(), static_cast<std::streamsize>(line.size()));
  line.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  strip_utf8_bom(line);
  line = line.substr(0, line.find('\n'));
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  return line;
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

/// Removes the entries of `dir` named PREFIX<pid>SUFFIX whose process is gone: what a run
/// killed before its commit left behind.
void remove_stale(const fs::path &dir, const std::string &prefix, const std::string &suffix)
{
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos ||
        process_alive(std::stol(digits)))
      continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

fs::path parent_or_dot(const fs::path &path) { return path.parent_path().empty() ? fs::path(".") : path.parent_path(); }

std::string staging_prefix(const fs::path &target) { return "." + target.filename().string() + ".staging-"; }

/// Records the first non-finite number written through it; AtomicTextFile::commit refuses then.
class FiniteNumbersOnly : public std::num_put<char> {
public:
  FiniteNumbersOnly(std::string name, std::shared_ptr<std::string> problem)
      : name_(std::move(name)), problem_(std::move(problem))
  {
  }

protected:
  iter_type do_put(iter_type out, std::ios_base &str, char fill, double v) const override
  {
    check(v);
    return std::num_put<char>::do_put(out, str, fill, v);
  }
  iter_type do_put(iter_type out, std::ios_base &str, char fill, long double v) const override
  {
    check(static_cast<double>(v));
    return std::num_put<char>::do_put(out, str, fill, v);
  }

private:
  void check(double v) const
  {
    if (!std::isfinite(v) && problem_->empty())
      *problem_ = name_ + ": a computed value is not finite (" + std::to_string(v) + ")";
  }
  std::string name_;
  std::shared_ptr<std::string> problem_;
};

}  // namespace

FileTell csv_header_starting(const std::string &prefix)
{
  return [prefix](const fs::path &path) { return first_line(path).compare(0, prefix.size(), prefix) == 0; };
}

FileTell text_starting(const std::string &prefix) { return csv_header_starting(prefix); }

FileTell vservo_image()
{
  return [](const fs::path &path) { return has_vservo_tag(path); };
}

FileTell avi_video()
{
  return [](const fs::path &path) {
    std::ifstream in(path, std::ios::binary);
    char head[12] = {};
    in.read(head, sizeof head);
    return in.gcount() == 12 && std::memcmp(head, "RIFF", 4) == 0 && std::memcmp(head + 8, "AVI ", 4) == 0;
  };
}

OutputKind csv_kind(const std::string &name, const std::string &header_prefix)
{
  return {name, csv_header_starting(header_prefix), "a CSV whose header starts '" + header_prefix + "'"};
}

OutputKind image_kind(const std::string &pattern)
{
  return {pattern, vservo_image(), "an image carrying the vservo tag"};
}

fs::path temporary_path(const fs::path &path)
{
  return parent_or_dot(path) / ("." + path.stem().string() + ".partial-" + std::to_string(::getpid()) +
                                path.extension().string());
}

fs::path kept_temporary_path(const fs::path &path)
{
  return parent_or_dot(path) / ("." + path.stem().string() + ".live-" + std::to_string(::getpid()) +
                                path.extension().string());
}

void check_not_interrupted(const fs::path &output)
{
  if (interrupt_pending())
    throw Interrupted("interrupted (Ctrl-C) before the results were complete; " + output.string() +
                      " was left as it was");
}

bool is_complete_avi(const fs::path &path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char head[12] = {};
  in.read(reinterpret_cast<char *>(head), sizeof head);
  if (in.gcount() != 12 || std::memcmp(head, "RIFF", 4) != 0 || std::memcmp(head + 8, "AVI ", 4) != 0)
    return false;
  std::uintmax_t riff_size = 0;
  for (int k = 7; k >= 4; --k)
    riff_size = (riff_size << 8) | head[k];
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  return !error && riff_size + 8 == size;
}

void check_replaceable(const fs::path &file, const OutputKind &kind, const std::string &command,
                       const std::string &option)
{
  if (file.empty())
    throw std::runtime_error(option + " is empty; expected a file name");
  if (is_standard_stream(file))
    throw std::runtime_error(option + " -: " + command + " writes this file by name, not to standard output; give "
                             "a file name (./- for a file named -)");
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (fs::is_directory(status))
    throw std::runtime_error(option + " " + file.string() + " is a directory; expected a file name");
  if (fs::exists(status) && !(fs::is_regular_file(status) && kind.tell(file)))
    throw std::runtime_error(option + " " + file.string() + " exists and is not an output of " + command +
                             " (expected " + kind.description + "); nothing was written: choose another name or "
                             "remove it");
  if (fs::is_directory(parent_or_dot(file)))
    remove_stale(parent_or_dot(file), "." + file.stem().string() + ".partial-", file.extension().string());
}

AtomicFile::AtomicFile(fs::path path, KilledRunTemporary killed)
    : path_(std::move(path)),
      temporary_(killed == KilledRunTemporary::kept ? kept_temporary_path(path_) : temporary_path(path_))
{
  std::error_code error;
  fs::create_directories(parent_or_dot(path_), error);
  if (error)
    throw std::runtime_error("cannot create the directory of " + path_.string() + ": " + error.message());
  out_.open(temporary_, std::ios::binary);
  if (!out_)
    throw std::runtime_error("cannot write " + temporary_.string() + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile()
{
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::finish_writing()
{
  if (finished_)
    return;
  if (non_finite_ && !non_finite_->empty())
    throw std::runtime_error(*non_finite_ + "; nothing was written");
  const auto write_error = [this] {
    return std::runtime_error("cannot write " + path_.string() + " (disk full or file too large?); nothing was "
                              "replaced");
  };
  out_.flush();
  if (!out_)
    throw write_error();
  out_.close();  // a close that fails (a delayed write error) sets failbit
  if (!out_)
    throw write_error();
  finished_ = true;
}

void AtomicFile::commit()
{
  finish_writing();
  check_not_interrupted(path_);
  rename_into_place();
}

void AtomicFile::rename_into_place()
{
  std::error_code error;
  fs::rename(temporary_, path_, error);
  if (error)
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + path_.string() + ": " +
                             error.message());
  committed_ = true;
}

void commit_all(const std::vector<AtomicFile *> &files)
{
  for (AtomicFile *file : files)
    file->finish_writing();
  for (AtomicFile *file : files)
    check_not_interrupted(file->path());
  for (AtomicFile *file : files)
    file->rename_into_place();
}

AtomicTextFile::AtomicTextFile(fs::path path, KilledRunTemporary killed) : AtomicFile(std::move(path), killed)
{
  non_finite_ = std::make_shared<std::string>();
  out_.imbue(std::locale(out_.getloc(), new FiniteNumbersOnly(this->path().string(), non_finite_)));
}

}  // namespace vservo

namespace vservo {

OutputDirectory::OutputDirectory(const fs::path &dir, std::string command, std::vector<OutputKind> kinds,
                                 std::string option)
    : dir_(dir), command_(std::move(command)), kinds_(std::move(kinds))
{
  if (dir.empty())
    throw std::runtime_error(option + " is empty; expected a directory");
  if (is_standard_stream(dir))
    throw std::runtime_error(option + " -: " + command_ + " writes a directory of files, which standard output "
                             "cannot hold; give a directory (./- for one named -)");
  const std::string named = option + " " + dir.string();
  std::error_code error;
  // "DIR/" (as tab completion writes it) names DIR: without the separator its last part is DIR.
  fs::path absolute = fs::absolute(dir).lexically_normal();
  while (absolute.filename().empty() && absolute.has_relative_path())
    absolute = absolute.parent_path();
  target_ = fs::weakly_canonical(absolute, error);
  if (error || target_.filename().empty())
    throw std::runtime_error(named + ": not usable as an output directory");
  const fs::path cwd = fs::current_path();
  if (std::mismatch(target_.begin(), target_.end(), cwd.begin(), cwd.end()).first == target_.end())
    throw std::runtime_error(named + " is the current directory or holds it; give a directory of its own");
  const fs::file_status status = fs::status(target_, error);
  if (fs::exists(status) && !fs::is_directory(status))
    throw std::runtime_error(named + " exists and is not a directory; nothing was written");
  if (fs::is_directory(status)) {
    const bool nested = std::any_of(kinds_.begin(), kinds_.end(),
                                    [](const OutputKind &k) { return k.pattern.find('/') != std::string::npos; });
    for (fs::recursive_directory_iterator it(target_, error), end; !error && it != end; it.increment(error)) {
      const std::string relative = fs::relative(it->path(), target_).string();
      if (it->is_directory() && !it->is_symlink() && nested)
        continue;
      const OutputKind *kind = it->is_regular_file() && !it->is_symlink() ? kind_of(relative) : nullptr;
      if (!kind)
        throw std::runtime_error(named + " holds " + quoted_excerpt(relative, 200) + ", which " + command_ +
                                 " does not write; nothing was written: choose another " + option + " or move it");
      if (!kind->tell(it->path()))
        throw std::runtime_error(named + " holds " + quoted_excerpt(relative, 200) + ", which is not an output of " +
                                 command_ + " (expected " + kind->description + "); nothing was written: choose "
                                 "another " + option + " or move it");
    }
    if (error)
      throw std::runtime_error(named + ": cannot list it: " + error.message());
  }
  const fs::path parent = target_.parent_path();
  fs::create_directories(parent, error);
  if (error)
    throw std::runtime_error("cannot create " + parent.string() + " for " + named + ": " + error.message());
  remove_stale(parent, staging_prefix(target_), "");
  staging_ = parent / (staging_prefix(target_) + std::to_string(::getpid()));
  fs::remove_all(staging_, error);
  // The staging directory takes the permissions of the directory it replaces.
  const bool created = fs::is_directory(status) ? fs::create_directory(staging_, target_, error)
                                                : fs::create_directory(staging_, error);
  if (!created || error)
    throw std::runtime_error("cannot write next to " + named + " (" + staging_.string() + ": " +
                             (error ? error.message() : std::string("exists")) + ")");
}

OutputDirectory::~OutputDirectory()
{
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

const OutputKind *OutputDirectory::kind_of(const std::string &relative) const
{
  for (const OutputKind &kind : kinds_)
    if (::fnmatch(kind.pattern.c_str(), relative.c_str(), FNM_PATHNAME) == 0)
      return &kind;
  return nullptr;
}

fs::path OutputDirectory::file(const std::string &name) const
{
  if (!kind_of(name))
    throw std::logic_error(command_ + " writes " + name + ", which is not among its declared outputs");
  const fs::path path = staging_ / name;
  if (path.has_parent_path() && path.parent_path() != staging_)
    fs::create_directories(path.parent_path());
  return path;
}

bool OutputDirectory::holds(const fs::path &file) const
{
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(file), error);
  return !error && resolved.parent_path() == target_;
}

bool OutputDirectory::contains(const fs::path &file) const
{
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(file), error);
  return !error && std::mismatch(target_.begin(), target_.end(), resolved.begin(), resolved.end()).first == target_.end();
}

fs::path OutputDirectory::place(const fs::path &file, const OutputKind &kind, const std::string &option) const
{
  if (holds(file)) {
    if (!kind_of(file.filename().string()))
      throw std::runtime_error(option + " " + file.string() + " is not among the files " + command_ + " keeps in " +
                               dir_.string() + " (expected " + kind.description + ")");
    return this->file(file.filename().string());
  }
  if (contains(file))
    throw std::runtime_error(option + " " + file.string() + " lies inside " + dir_.string() +
                             ", which is replaced whole; name a file directly in it or outside it");
  check_replaceable(file, kind, command_, option);
  return file;
}

void OutputDirectory::commit()
{
  check_not_interrupted(dir_);
  std::error_code error;
  for (fs::recursive_directory_iterator it(staging_, error), end; !error && it != end; it.increment(error))
    if (!it->is_directory() && !kind_of(fs::relative(it->path(), staging_).string()))
      throw std::logic_error(command_ + " wrote " + it->path().filename().string() +
                             ", which is not among its declared outputs");
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    // The directory exists (rename does not replace a non-empty one): swap the two in one
    // step, so that at every instant the path holds one complete set.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS)
        throw std::runtime_error("cannot put " + staging_.string() + " in place of " + dir_.string() + ": " +
                                 std::strerror(errno));
      // A file system without the exchange: two renames, the old set kept until the new is in place.
      const fs::path old = target_.parent_path() / (staging_.filename().string() + "-old");
      fs::rename(target_, old);
      fs::rename(staging_, target_);
      fs::rename(old, staging_);
    }
    fs::remove_all(staging_, error);  // now the previous run's files; a leftover is removed next time
  }
  committed_ = true;
}

}  // namespace vservo
