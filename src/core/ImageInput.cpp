#include <vservo/core/ImageInput.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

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

/// The last bytes of a file, to recognise truncation: OpenCV decodes a cut-off JPEG with a
/// warning only, filling the missing rows with grey.
std::string truncation_error(const std::filesystem::path &path)
{
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    // A PNG ends with the 12-byte IEND chunk.
    const std::string tail = file_bytes(path, -12, 12);
    if (tail.size() < 12 || tail.compare(4, 4, "IEND") != 0)
      return "truncated PNG (no IEND chunk at the end)";
  } else if (ext == ".jpg" || ext == ".jpeg") {
    const std::string tail = file_bytes(path, -2, 2);
    if (tail.size() < 2 || static_cast<unsigned char>(tail[0]) != 0xFF || static_cast<unsigned char>(tail[1]) != 0xD9)
      return "truncated JPEG (no end-of-image marker)";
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
  const std::filesystem::file_status status = std::filesystem::status(path, status_error);
  if (!std::filesystem::exists(status)) {
    error = "no such file";
    return {};
  }
  if (std::filesystem::is_directory(status)) {
    error = "is a directory, expected an image file";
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
    if (image.empty())
      error = "not a readable image";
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
