#pragma once
// Writing results so that a failed or interrupted run never leaves files that look complete.

#include <filesystem>
#include <fstream>
#include <string>

namespace vservo {

/// Creates `dir` (and parents) when missing and checks that a file can be created in it.
/// Throws std::runtime_error naming the directory before any work is done.
void prepare_output_directory(const std::filesystem::path &dir);

/// A text file written under a temporary name and renamed into place by commit().
/// Destroyed without commit(), it removes the temporary and leaves `path` untouched.
class AtomicTextFile {
public:
  explicit AtomicTextFile(std::filesystem::path path);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile &) = delete;
  AtomicTextFile &operator=(const AtomicTextFile &) = delete;

  std::ostream &stream() { return out_; }
  /// Flushes, checks for write errors and renames the temporary to the final path.
  void commit();

  const std::filesystem::path &path() const { return path_; }

private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace vservo
