// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/TaggedImage.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

#include <vservo/io/OutputFiles.h>

namespace vservo {
namespace {

using Bytes = std::vector<unsigned char>;

const std::string kTag = "vservo";
const std::string kPngKeyword = "Software";
const unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::string lower_extension(const std::filesystem::path &path)
{
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void put_be32(Bytes &out, std::uint32_t v)
{
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<unsigned char>(v >> shift));
}

std::uint32_t get_be32(const Bytes &in, std::size_t at)
{
  return (std::uint32_t(in[at]) << 24) | (std::uint32_t(in[at + 1]) << 16) | (std::uint32_t(in[at + 2]) << 8) |
         std::uint32_t(in[at + 3]);
}

// cv::imwrite and vpImageIo write no text metadata, so the tag goes in by hand, after the
// PNG header chunk (IHDR: 8 bytes of signature, then 4 + 4 + 13 + 4).
void insert_png_tag(Bytes &png)
{
  Bytes chunk;
  put_be32(chunk, static_cast<std::uint32_t>(kPngKeyword.size() + 1 + kTag.size()));
  const std::string body = "tEXt" + kPngKeyword + std::string(1, '\0') + kTag;
  chunk.insert(chunk.end(), body.begin(), body.end());
  put_be32(chunk, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef *>(body.data()),
                                                   static_cast<uInt>(body.size()))));
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());
}

bool png_has_tag(const Bytes &png)
{
  if (png.size() < 8 || !std::equal(kPngSignature, kPngSignature + 8, png.begin()))
    return false;
  const std::string wanted = kPngKeyword + std::string(1, '\0') + kTag;
  for (std::size_t at = 8; at + 8 <= png.size();) {
    const std::size_t length = get_be32(png, at);
    const std::string type(png.begin() + static_cast<long>(at + 4), png.begin() + static_cast<long>(at + 8));
    if (type == "IDAT" || type == "IEND" || at + 12 + length > png.size())
      return false;
    if (type == "tEXt" && length >= wanted.size() &&
        std::equal(wanted.begin(), wanted.end(), png.begin() + static_cast<long>(at + 8)))
      return true;
    at += 12 + length;
  }
  return false;
}

// A PPM header comment right after the magic number "P6\n" (or "P5\n").
void insert_ppm_tag(Bytes &ppm)
{
  const std::string comment = "# " + kTag + "\n";
  ppm.insert(ppm.begin() + 3, comment.begin(), comment.end());
}

bool ppm_has_tag(const Bytes &ppm)
{
  const std::string head(ppm.begin(), ppm.begin() + static_cast<long>(std::min<std::size_t>(ppm.size(), 64)));
  return head.size() > 3 && head[0] == 'P' && (head[1] == '5' || head[1] == '6') &&
         head.compare(3, kTag.size() + 3, "# " + kTag + "\n") == 0;
}

// A JPEG comment segment (FF FE, 2-byte length including itself) right after the start marker.
void insert_jpeg_tag(Bytes &jpeg)
{
  const Bytes segment{0xFF, 0xFE, 0, static_cast<unsigned char>(kTag.size() + 2)};
  Bytes inserted = segment;
  inserted.insert(inserted.end(), kTag.begin(), kTag.end());
  jpeg.insert(jpeg.begin() + 2, inserted.begin(), inserted.end());
}

bool jpeg_has_tag(const Bytes &jpeg)
{
  return jpeg.size() > 6 + kTag.size() && jpeg[0] == 0xFF && jpeg[1] == 0xD8 && jpeg[2] == 0xFF && jpeg[3] == 0xFE &&
         std::equal(kTag.begin(), kTag.end(), jpeg.begin() + 6);
}

Bytes file_head(const std::filesystem::path &path, std::size_t count)
{
  std::ifstream in(path, std::ios::binary);
  Bytes bytes(count);
  in.read(reinterpret_cast<char *>(bytes.data()), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

}  // namespace

bool is_taggable_image_name(const std::filesystem::path &path)
{
  const std::string ext = lower_extension(path);
  return ext == ".png" || ext == ".ppm" || ext == ".jpg" || ext == ".jpeg";
}

std::vector<unsigned char> encode_tagged_image(const cv::Mat &image, const std::string &extension)
{
  const std::string ext = lower_extension("x" + extension);
  if (!is_taggable_image_name("x" + ext))
    throw std::runtime_error("cannot write images as '" + extension + "' (use .png, .ppm, .jpg or .jpeg)");
  Bytes bytes;
  if (!cv::imencode(ext, image, bytes) || bytes.size() < 33)
    throw std::runtime_error("cannot encode a " + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                             " image as " + ext);
  if (ext == ".png")
    insert_png_tag(bytes);
  else if (ext == ".ppm")
    insert_ppm_tag(bytes);
  else
    insert_jpeg_tag(bytes);
  return bytes;
}

void write_tagged_image(const std::filesystem::path &path, const cv::Mat &image)
{
  const Bytes bytes = encode_tagged_image(image, path.extension().string());
  AtomicFile file(path);
  file.stream().write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

bool has_vservo_tag(const std::filesystem::path &path)
{
  // The tag sits before the pixel data: the first kilobytes hold it (matplotlib writes a few
  // text chunks first).
  const Bytes head = file_head(path, 4096);
  return png_has_tag(head) || ppm_has_tag(head) || jpeg_has_tag(head);
}

}  // namespace vservo
