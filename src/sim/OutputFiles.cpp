#include "sim/OutputFiles.h"

#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace vservo {

void prepare_output_directory(const std::filesystem::path &dir)
{
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error("cannot create output directory " + dir.string() + ": " + error.message());
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("output path " + dir.string() + " exists and is not a directory");
  const std::filesystem::path probe = dir / (".vservo-write-test-" + std::to_string(::getpid()));
  {
    std::ofstream test(probe);
    if (!test)
      throw std::runtime_error("output directory " + dir.string() + " is not writable");
  }
  std::filesystem::remove(probe, error);
}

AtomicTextFile::AtomicTextFile(std::filesystem::path path)
    : path_(std::move(path)), temporary_(path_.string() + ".partial-" + std::to_string(::getpid()))
{
  out_.open(temporary_);
  if (!out_)
    throw std::runtime_error("cannot write " + temporary_.string());
}

AtomicTextFile::~AtomicTextFile()
{
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicTextFile::commit()
{
  out_.flush();
  if (!out_)
    throw std::runtime_error("write error on " + temporary_.string() + " (disk full?)");
  out_.close();
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error)
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + path_.string() + ": " +
                             error.message());
  committed_ = true;
}

}  // namespace vservo
