// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SequencePlan.h>

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/ClutterBackground.h>

namespace vservo {
namespace {

// One ranged value's path: min + (max - min) * (1 - cos(rate * t + phase)) / 2.
class SlowPath {
public:
  SlowPath(const ValueRange &range, double cycles, cv::RNG &rng)
      : range_(range), phase_(rng.uniform(0.0, 2 * CV_PI)), rate_(2 * CV_PI * cycles * rng.uniform(0.7, 1.3))
  {
  }
  double at(double t) const { return range_.min + (range_.max - range_.min) * 0.5 * (1.0 - std::cos(rate_ * t + phase_)); }

private:
  ValueRange range_;
  double phase_;
  double rate_;
};

std::string frame_name(const std::string &prefix, int index)
{
  std::string number = std::to_string(index + 1);
  if (number.size() < 3)
    number.insert(0, 3 - number.size(), '0');
  return prefix + "_" + number + ".png";
}

// Moves the view's centre onto a random image border, a little either side of it.
void push_out_of_view(MarkerView &view, double half_size, const cv::Size &image, cv::RNG &rng)
{
  const double offset = rng.uniform(-0.2, 0.25) * half_size;
  switch (rng.uniform(0, 4)) {
  case 0:
    view.centre_px.x = -0.5 + offset;
    break;
  case 1:
    view.centre_px.x = image.width - 0.5 - offset;
    break;
  case 2:
    view.centre_px.y = -0.5 + offset;
    break;
  default:
    view.centre_px.y = image.height - 0.5 - offset;
    break;
  }
}

// A rotated rectangle of `side_fraction` of the marker's size, centred on a random artwork
// point of the marker's inner 80 %.
Occluder occluder_on_marker(const SyntheticScene &scene, const GroundTruthFrame &truth, double side_fraction,
                            cv::RNG &rng)
{
  const double w = scene.artwork().image.getWidth(), h = scene.artwork().image.getHeight();
  const cv::Point2d centre =
      apply_homography(truth.geometry->artwork_to_image, {rng.uniform(0.1, 0.9) * w, rng.uniform(0.1, 0.9) * h});
  const double side = side_fraction * 2.0 * scene.projected_half_size(truth) / std::sqrt(2.0);
  const double aspect = rng.uniform(0.5, 2.0), angle = rng.uniform(0.0, CV_PI);
  const cv::Point2d a = side * std::sqrt(aspect) / 2.0 * cv::Point2d(std::cos(angle), std::sin(angle));
  const cv::Point2d b = side / std::sqrt(aspect) / 2.0 * cv::Point2d(-std::sin(angle), std::cos(angle));
  Occluder o;
  o.polygon = {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
  o.bgr = cv::Scalar(rng.uniform(40, 200), rng.uniform(40, 200), rng.uniform(40, 200));
  return o;
}

/// The plate's outline in the image (convex while the plate is in front of the camera).
std::vector<cv::Point2f> plate_outline(const SyntheticScene &scene, const GroundTruthFrame &truth)
{
  const double w = scene.artwork().image.getWidth() - 0.5, h = scene.artwork().image.getHeight() - 0.5;
  std::vector<cv::Point2f> outline;
  for (const cv::Point2d &corner : {cv::Point2d(-0.5, -0.5), cv::Point2d(w, -0.5), cv::Point2d(w, h), cv::Point2d(-0.5, h)})
    outline.emplace_back(apply_homography(truth.geometry->artwork_to_image, corner));
  return outline;
}

/// Area of the convex polygons' intersection / area of `plate`.
double covered_fraction(const std::vector<cv::Point2f> &plate, const std::vector<cv::Point2f> &other)
{
  const double area = cv::contourArea(plate);
  if (!(area > 0.0))
    return 0.0;
  std::vector<cv::Point2f> common;
  return std::clamp(static_cast<double>(cv::intersectConvexConvex(plate, other, common)) / area, 0.0, 1.0);
}

/// How much of the plate the frame shows and how much its occluders hide.
void measure_plate(const SyntheticScene &scene, PlannedFrame &f)
{
  const GroundTruthFrame truth = scene.ground_truth(f.view, f.name);
  if (!truth.geometry)
    return;
  const std::vector<cv::Point2f> plate = plate_outline(scene, truth);
  const cv::Size image = scene.camera().image_size;
  const std::vector<cv::Point2f> frame{{-0.5f, -0.5f}, {image.width - 0.5f, -0.5f},
                                       {image.width - 0.5f, image.height - 0.5f}, {-0.5f, image.height - 0.5f}};
  f.plate_in_view = covered_fraction(plate, frame);
  f.occluded_fraction = 0.0;
  for (const Occluder &o : f.conditions.occluders) {
    std::vector<cv::Point2f> polygon(o.polygon.begin(), o.polygon.end());
    f.occluded_fraction += covered_fraction(plate, polygon);
  }
}

}  // namespace

std::vector<PlannedFrame> plan_sequence(const SequenceSpec &spec, const SyntheticScene &scene, const std::string &prefix)
{
  validate_sequence_spec(spec);
  cv::RNG rng(spec.seed);
  const double c = spec.cycles;
  const SlowPath u(spec.u_px, c, rng), v(spec.v_px, c, rng), distance(spec.distance_m, c, rng),
      roll(spec.roll_deg, c, rng), tilt_x(spec.tilt_x_deg, c, rng), tilt_y(spec.tilt_y_deg, c, rng),
      gain(spec.gain, c, rng), gradient(spec.gradient, c, rng), gamma(spec.gamma, c, rng),
      blur(spec.blur_sigma_px, c, rng), motion(spec.motion_blur_px, c, rng), noise(spec.noise_sigma, c, rng),
      jpeg(spec.jpeg_quality, c, rng);
  const double gradient_phase = rng.uniform(0.0, 2 * CV_PI);

  std::vector<PlannedFrame> plan;
  for (int k = 0; k < spec.frames; ++k) {
    const double t = spec.frames > 1 ? static_cast<double>(k) / (spec.frames - 1) : 0.0;
    cv::RNG frame_rng(spec.seed * 1000003ULL + static_cast<std::uint64_t>(k) + 1);
    PlannedFrame f;
    f.name = frame_name(prefix, k);
    f.view.centre_px = {u.at(t), v.at(t)};
    f.view.distance_m = distance.at(t);
    f.view.roll_deg = roll.at(t);
    f.view.tilt_x_deg = tilt_x.at(t);
    f.view.tilt_y_deg = tilt_y.at(t);
    SyntheticConditions &s = f.conditions;
    s.sensor.illumination_gain = gain.at(t);
    s.sensor.blur_sigma_px = blur.at(t);
    s.sensor.noise_sigma = noise.at(t);
    s.sensor.noise_seed = spec.seed;
    s.gradient = gradient.at(t);
    s.gradient_angle_rad = gradient_phase + CV_PI * t;  // the light turns slowly
    s.gamma = gamma.at(t);
    s.motion_blur_px = motion.at(t);
    s.motion_blur_angle_rad = frame_rng.uniform(0.0, CV_PI);
    s.jpeg_quality = static_cast<int>(std::lround(jpeg.at(t)));

    // Drawn for every frame, used or not, so one probability never shifts another's draws.
    const bool push = frame_rng.uniform(0.0, 1.0) < spec.out_of_view_probability;
    const bool occlude = frame_rng.uniform(0.0, 1.0) < spec.occlusion_probability;
    const double occluder_size = frame_rng.uniform(spec.occlusion_size.min, spec.occlusion_size.max + 1e-12);
    if (push) {
      push_out_of_view(f.view, scene.projected_half_size(scene.ground_truth(f.view, f.name)),
                       scene.camera().image_size, frame_rng);
      f.out_of_view = true;
    }
    if (occlude) {
      s.occluders.push_back(occluder_on_marker(scene, scene.ground_truth(f.view, f.name), occluder_size, frame_rng));
      f.occluded = true;
    }
    measure_plate(scene, f);
    plan.push_back(f);
  }
  return plan;
}

vpImage<vpRGBa> sequence_background(const SequenceSpec &spec, const std::filesystem::path &spec_dir)
{
  if (spec.background == "default")
    return draw_default_background();
  if (spec.background == "clutter")
    return draw_cluttered_background(spec.seed);
  const std::filesystem::path path(spec.background);
  return load_background((path.is_absolute() ? path : spec_dir / path).string());
}

}  // namespace vservo
