// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/ImageInput.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include <vservo/core/InputPath.h>
#include <vservo/core/SilencedStderr.h>

namespace vservo {
namespace {

std::string lower_extension(const std::filesystem::path &path)
{
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string file_bytes(const std::filesystem::path &path, std::streamoff offset, std::size_t count)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(offset, offset < 0 ? std::ios::end : std::ios::beg);
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

/// "not a PNG file (...)" when the file does not start like its extension's format, else "".
std::string signature_error(const std::filesystem::path &path)
{
  const std::string ext = lower_extension(path);
  const std::string head = file_bytes(path, 0, 8);
  const auto starts = [&](const std::string &bytes) { return head.compare(0, bytes.size(), bytes) == 0; };
  if (ext == ".png" && !starts(std::string("\x89PNG\r\n\x1a\n", 8)))
    return "not a PNG file (it does not start with the PNG signature)";
  if ((ext == ".jpg" || ext == ".jpeg") && !starts("\xFF\xD8\xFF"))
    return "not a JPEG file (it does not start with the JPEG start-of-image marker)";
  if (ext == ".bmp" && !starts("BM"))
    return "not a BMP file (it does not start with 'BM')";
  if ((ext == ".ppm" || ext == ".pgm") && (head.size() < 2 || head[0] != 'P' || head[1] < '1' || head[1] > '6'))
    return "not a PPM/PGM file (it does not start with P1..P6)";
  if ((ext == ".tif" || ext == ".tiff") && !starts(std::string("II*\0", 4)) && !starts(std::string("MM\0*", 4)))
    return "not a TIFF file (it does not start with II* or MM*)";
  return "";
}

/// "truncated PNG/JPEG (...)" for a file cut before its end marker, else "": OpenCV decodes a
/// cut-off JPEG with a warning only, filling the missing rows with grey. Data after the end
/// marker (a trailer some cameras and editors append) is no truncation: the libraries ignore it.
std::string truncation_error(const std::filesystem::path &path)
{
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    // The chunks from the 8-byte signature on: length, type, data, CRC, until IEND.
    std::ifstream in(path, std::ios::binary);
    std::streamoff position = 8;
    for (int chunk = 0; chunk < 1000000; ++chunk) {
      in.seekg(position);
      unsigned char head[8];
      if (!in.read(reinterpret_cast<char *>(head), sizeof head))
        return "truncated PNG (no IEND chunk: the file ends inside chunk " + std::to_string(chunk + 1) + ")";
      const std::uint32_t length = (std::uint32_t{head[0]} << 24) | (std::uint32_t{head[1]} << 16) |
                                   (std::uint32_t{head[2]} << 8) | std::uint32_t{head[3]};
      if (std::string(reinterpret_cast<const char *>(head + 4), 4) == "IEND")
        return "";
      position += 12 + static_cast<std::streamoff>(length);
    }
    return "not a PNG file (more than a million chunks)";
  }
  if (ext == ".jpg" || ext == ".jpeg") {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.find("\xFF\xD9", 2) == std::string::npos)
      return "truncated JPEG (no end-of-image marker)";
  }
  return "";
}

/// The decoder's own reason in what it printed ("libpng error: IDAT: CRC error", libjpeg's
/// "Premature end of JPEG file"), without OpenCV's log lines; "" when it printed none.
std::string library_reason(const std::string &printed)
{
  std::istringstream lines(printed);
  for (std::string line; std::getline(lines, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    if (!line.empty() && line.front() != '[')
      return line;
  }
  return "";
}

}  // namespace

bool is_image_file_name(const std::filesystem::path &path)
{
  static const std::array<const char *, 8> extensions{".png", ".jpg", ".jpeg", ".ppm", ".pgm", ".bmp", ".tif", ".tiff"};
  const std::string ext = lower_extension(path);
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

cv::Mat decode_image_file(const std::filesystem::path &path, std::string &error)
{
  std::error_code status_error;
  const std::string problem = regular_file_problem(path);
  if (!problem.empty()) {
    error = problem == "a directory" ? "is a directory, expected an image file" : problem;
    return {};
  }
  const auto size = std::filesystem::file_size(path, status_error);
  if (status_error) {
    error = "cannot read: " + status_error.message();
    return {};
  }
  if (size == 0) {
    error = "empty file (0 bytes)";
    return {};
  }
  error = signature_error(path);
  if (error.empty())
    error = truncation_error(path);
  if (!error.empty())
    return {};
  cv::Mat image;
  try {
    const SilencedStderr quiet;
    image = cv::imread(path.string(), cv::IMREAD_COLOR);
    const std::string reason = library_reason(quiet.captured());
    if (image.empty()) {
      error = "not a readable image" + (reason.empty() ? std::string() : " (" + reason + ")");
    } else if (reason.find("Premature end of JPEG file") != std::string::npos) {
      error = "truncated JPEG (libjpeg: " + reason + ")";
      image.release();
    }
  } catch (const cv::Exception &e) {
    error = "cannot decode the image (" + e.err + ")";
  } catch (const std::bad_alloc &) {
    error = "cannot decode the image (too large for memory)";
  }
  return image;
}

cv::Mat read_image_file(const std::filesystem::path &path, const std::string &what, int max_side)
{
  std::string error;
  const cv::Mat image = decode_image_file(path, error);
  if (!error.empty())
    throw std::runtime_error(what + " " + path.string() + ": " + error);
  if (image.cols < 2 || image.rows < 2)
    throw std::runtime_error(what + " " + path.string() + " is smaller than 2 x 2 pixels");
  if (image.cols > max_side || image.rows > max_side)
    throw std::runtime_error(what + " " + path.string() + " is " + std::to_string(image.cols) + " x " +
                             std::to_string(image.rows) + " pixels, more than " + std::to_string(max_side) +
                             " a side");
  return image;
}

}  // namespace vservo
