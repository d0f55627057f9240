#include "sim/SequenceSpec.h"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace vservo {
namespace {

std::string range_text(const ValueRange &r)
{
  std::ostringstream out;
  out << '[' << r.min << ", " << r.max << ']';
  return out.str();
}

void check_range(const std::string &key, const ValueRange &r, double lowest, double highest, const char *domain)
{
  if (!(std::isfinite(r.min) && std::isfinite(r.max) && r.min <= r.max && r.min >= lowest && r.max <= highest))
    throw std::invalid_argument("key '" + key + "': expected [min, max] with min <= max, " + domain + ", got " +
                                range_text(r));
}

void check_value(const std::string &key, double v, double lowest, double highest, const char *domain)
{
  if (!(std::isfinite(v) && v >= lowest && v <= highest))
    throw std::invalid_argument("key '" + key + "': expected " + domain + ", got " + std::to_string(v));
}

double read_number(const cv::FileNode &node, const std::string &key)
{
  if (!node.isReal() && !node.isInt())
    throw std::invalid_argument("key '" + key + "': expected a number");
  return node.real();
}

ValueRange read_range(const cv::FileNode &node, const std::string &key)
{
  if (node.isSeq()) {
    if (node.size() != 2)
      throw std::invalid_argument("key '" + key + "': expected [min, max] (two numbers), got " +
                                  std::to_string(node.size()) + " values");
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
        throw std::invalid_argument("key '" + k + "': expected a text");
      field = n.string();
    };
  };
  return {
      {"description", text(s.description)},
      {"frames",
       [&s](const cv::FileNode &n, const std::string &k) {
         if (!n.isInt())
           throw std::invalid_argument("key '" + k + "': expected a whole number of frames");
         s.frames = static_cast<int>(n);
       }},
      {"seed",
       [&s](const cv::FileNode &n, const std::string &k) {
         if (!n.isInt() || static_cast<int>(n) < 0)
           throw std::invalid_argument("key '" + k + "': expected a whole number >= 0");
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
    throw std::invalid_argument("key 'frames': expected 1..10000, got " + std::to_string(s.frames));
  check_value("cycles", s.cycles, 0.0, 1000.0, "a number in 0..1000");
  if (s.background.empty())
    throw std::invalid_argument("key 'background': expected default, clutter or an image file");
  check_range("u_px", s.u_px, -2000, 3000, "pixels in -2000..3000");
  check_range("v_px", s.v_px, -2000, 3000, "pixels in -2000..3000");
  check_range("distance_m", s.distance_m, 0.05, 2.7, "metres in 0.05..2.7 (the background is 2.8 m away)");
  check_range("roll_deg", s.roll_deg, -3600, 3600, "degrees");
  check_range("tilt_x_deg", s.tilt_x_deg, -89, 89, "degrees in -89..89");
  check_range("tilt_y_deg", s.tilt_y_deg, -89, 89, "degrees in -89..89");
  check_range("gain", s.gain, 0.0, 100.0, "a factor in 0..100");
  check_range("gradient", s.gradient, 0.0, 10.0, "a relative slope in 0..10");
  check_range("gamma", s.gamma, 0.01, 100.0, "an exponent in 0.01..100");
  check_range("blur_sigma_px", s.blur_sigma_px, 0.0, 100.0, "pixels in 0..100");
  check_range("motion_blur_px", s.motion_blur_px, 0.0, 500.0, "pixels in 0..500");
  check_range("noise_sigma", s.noise_sigma, 0.0, 255.0, "grey levels in 0..255");
  check_range("jpeg_quality", s.jpeg_quality, 0.0, 100.0, "0 (none) or a quality in 1..100");
  if (s.jpeg_quality.min == 0.0 && s.jpeg_quality.max > 0.0)
    throw std::invalid_argument("key 'jpeg_quality': expected 0 (no compression) or a range within 1..100, got " +
                                range_text(s.jpeg_quality));
  check_value("occlusion_probability", s.occlusion_probability, 0.0, 1.0, "a probability in 0..1");
  check_range("occlusion_size", s.occlusion_size, 0.01, 1.0, "a fraction of the marker's size in 0.01..1");
  check_value("out_of_view_probability", s.out_of_view_probability, 0.0, 1.0, "a probability in 0..1");
}

SequenceSpec load_sequence_spec(const std::filesystem::path &path)
{
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("sequence spec " + path.string() + ": no such file");
  SequenceSpec spec;
  try {
    const cv::FileStorage storage(path.string(), cv::FileStorage::READ);
    const cv::FileNode root = storage.root();
    if (!root.isMap())
      throw std::invalid_argument("expected a YAML map of key: value lines");
    const std::map<std::string, KeyReader> readers = key_readers(spec);
    for (const cv::FileNode &node : root) {
      const auto reader = readers.find(node.name());
      if (reader == readers.end()) {
        std::string known;
        for (const auto &[key, unused] : readers)
          known += (known.empty() ? "" : ", ") + key;
        throw std::invalid_argument("unknown key '" + node.name() + "'; known keys: " + known);
      }
      reader->second(node, node.name());
    }
    validate_sequence_spec(spec);
  } catch (const cv::Exception &e) {
    throw std::runtime_error("sequence spec " + path.string() +
                             ": not a valid OpenCV YAML file (it must start with %YAML:1.0): " + e.err);
  } catch (const std::invalid_argument &e) {
    throw std::runtime_error("sequence spec " + path.string() + ": " + e.what());
  }
  return spec;
}

}  // namespace vservo
