// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SequenceSpec.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>

#include <vservo/core/TextInput.h>
#include <vservo/core/YamlFile.h>
#include <vservo/core/ValidRange.h>

namespace vservo {
namespace {

std::string range_text(const ValueRange &r)
{
  std::ostringstream out;
  out << '[' << r.min << ", " << r.max << ']';
  return out.str();
}

[[noreturn]] void key_error(const std::string &key, const std::string &what)
{
  throw YamlKeyError(key, "key '" + key + "': " + what);
}

void check_range(const std::string &key, const ValueRange &r, const ValidRange &valid)
{
  if (!(std::isfinite(r.min) && std::isfinite(r.max) && r.min <= r.max && valid.contains(r.min) &&
        valid.contains(r.max)))
    key_error(key, "expected [min, max] with min <= max, in " + valid.text() + ", got " + range_text(r));
}

void check_value(const std::string &key, double v, const ValidRange &valid)
{
  if (!(std::isfinite(v) && valid.contains(v)))
    key_error(key, "expected " + valid.text() + ", got " + std::to_string(v));
}

double read_number(const cv::FileNode &node, const std::string &key)
{
  if (!node.isReal() && !node.isInt())
    key_error(key, "expected a number");
  return node.real();
}

ValueRange read_range(const cv::FileNode &node, const std::string &key)
{
  if (node.isSeq()) {
    if (node.size() != 2)
      key_error(key, "expected [min, max] (two numbers), got " + std::to_string(node.size()) + " values");
    return {read_number(node[0], key), read_number(node[1], key)};
  }
  const double v = read_number(node, key);
  return {v, v};
}

using KeyReader = std::function<void(const cv::FileNode &, const std::string &)>;

std::map<std::string, KeyReader> key_readers(SequenceSpec &s)
{
  const auto range = [](ValueRange &field) {
    return [&field](const cv::FileNode &n, const std::string &k) { field = read_range(n, k); };
  };
  const auto number = [](double &field) {
    return [&field](const cv::FileNode &n, const std::string &k) { field = read_number(n, k); };
  };
  const auto text = [](std::string &field) {
    return [&field](const cv::FileNode &n, const std::string &k) {
      if (!n.isString())
        key_error(k, "expected a text");
      field = n.string();
    };
  };
  return {
      {"description", text(s.description)},
      {"frames",
       [&s](const cv::FileNode &n, const std::string &k) {
         if (!n.isInt())
           key_error(k, "expected a whole number of frames");
         s.frames = static_cast<int>(n);
       }},
      {"seed",
       [&s](const cv::FileNode &n, const std::string &k) {
         if (!n.isInt() || static_cast<int>(n) < 0)
           key_error(k, "expected a whole number >= 0");
         s.seed = static_cast<std::uint64_t>(static_cast<int>(n));
       }},
      {"cycles", number(s.cycles)},
      {"background", text(s.background)},
      {"u_px", range(s.u_px)},
      {"v_px", range(s.v_px)},
      {"distance_m", range(s.distance_m)},
      {"roll_deg", range(s.roll_deg)},
      {"tilt_x_deg", range(s.tilt_x_deg)},
      {"tilt_y_deg", range(s.tilt_y_deg)},
      {"gain", range(s.gain)},
      {"gradient", range(s.gradient)},
      {"gamma", range(s.gamma)},
      {"blur_sigma_px", range(s.blur_sigma_px)},
      {"motion_blur_px", range(s.motion_blur_px)},
      {"noise_sigma", range(s.noise_sigma)},
      {"jpeg_quality", range(s.jpeg_quality)},
      {"occlusion_probability", number(s.occlusion_probability)},
      {"occlusion_size", range(s.occlusion_size)},
      {"out_of_view_probability", number(s.out_of_view_probability)},
  };
}

}  // namespace

void validate_sequence_spec(const SequenceSpec &s)
{
  if (s.frames < 1 || s.frames > 10000)
    key_error("frames", "expected 1..10000, got " + std::to_string(s.frames));
  check_value("cycles", s.cycles, ValidRange{0.0, 1000.0, ""});
  if (s.background.empty())
    key_error("background", "expected default, clutter or an image file");
  check_range("u_px", s.u_px, valid::image_position_px);
  check_range("v_px", s.v_px, valid::image_position_px);
  check_range("distance_m", s.distance_m, valid::marker_distance_m);
  check_range("roll_deg", s.roll_deg, valid::roll_deg);
  check_range("tilt_x_deg", s.tilt_x_deg, valid::tilt_deg);
  check_range("tilt_y_deg", s.tilt_y_deg, valid::tilt_deg);
  check_range("gain", s.gain, valid::illumination_gain);
  check_range("gradient", s.gradient, valid::illumination_gradient);
  check_range("gamma", s.gamma, valid::gamma);
  check_range("blur_sigma_px", s.blur_sigma_px, valid::blur_sigma_px);
  check_range("motion_blur_px", s.motion_blur_px, valid::motion_blur_px);
  check_range("noise_sigma", s.noise_sigma, valid::noise_sigma);
  // 0 = no JPEG compression, else a quality.
  if (!(s.jpeg_quality.min == 0.0 && s.jpeg_quality.max == 0.0))
    check_range("jpeg_quality", s.jpeg_quality, valid::jpeg_quality);
  check_value("occlusion_probability", s.occlusion_probability, ValidRange{0.0, 1.0, ""});
  check_range("occlusion_size", s.occlusion_size, ValidRange{0.01, 1.0, "of the marker's size"});
  check_value("out_of_view_probability", s.out_of_view_probability, ValidRange{0.0, 1.0, ""});
}

SequenceSpec load_sequence_spec(const std::filesystem::path &path)
{
  const YamlFile file(path, "sequence spec");
  SequenceSpec spec;
  try {
    const std::map<std::string, KeyReader> readers = key_readers(spec);
    for (const cv::FileNode &node : file.root()) {
      const auto reader = readers.find(node.name());
      if (reader == readers.end()) {
        std::string known;
        for (const auto &[key, unused] : readers)
          known += (known.empty() ? "" : ", ") + key;
        file.fail(node.name(), "unknown key " + quoted_excerpt(node.name()) + "; known keys: " + known);
      }
      reader->second(node, node.name());
    }
    validate_sequence_spec(spec);
  } catch (const YamlKeyError &e) {
    file.fail(e.key(), e.what());
  }
  return spec;
}

}  // namespace vservo
