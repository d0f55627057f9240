// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorMarkerModel.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/features/MarkerDetection.h>
#include <vservo/features/color/ColorPlateEdges.h>

namespace vservo::color_marker {
namespace {

/// The artwork's side in pixels (Marker1.ppm).
constexpr double kArtworkSide = 250.0;
/// Appearance samples: a grid of this step (artwork px), none closer than kEdgeGap to a
/// disc's edge or the plate's: 20 px of motion blur at the largest plate of the sequences
/// smears about 12 artwork px either side of an edge.
constexpr double kSampleStep = 9.0;
constexpr double kEdgeGap = 12.0;

/// The artwork's class at a sample, or ColorClass::other when it lies near an edge.
ColorClass artwork_class(const cv::Point2d &p)
{
  if (p.x < kEdgeGap || p.y < kEdgeGap || p.x > kArtworkSide - kEdgeGap || p.y > kArtworkSide - kEdgeGap)
    return ColorClass::other;
  for (int k = 0; k < 4; ++k) {
    const double d = cv::norm(p - kArtworkPoints[k]);
    if (std::abs(d - kDiscRadius) < kEdgeGap)
      return ColorClass::other;
    if (d < kDiscRadius)
      return k == 0 ? ColorClass::red : ColorClass::blue;
  }
  return ColorClass::plate;
}

struct Sample {
  cv::Point2d at;
  ColorClass expected;
  int disc;  ///< the disc the sample lies in, -1 on the plate
};

int disc_at(const cv::Point2d &p)
{
  for (int k = 0; k < 4; ++k)
    if (cv::norm(p - kArtworkPoints[static_cast<std::size_t>(k)]) < kDiscRadius)
      return k;
  return -1;
}

const std::vector<Sample> &appearance_samples()
{
  static const std::vector<Sample> samples = [] {
    std::vector<Sample> s;
    for (double y = kSampleStep / 2; y < kArtworkSide; y += kSampleStep)
      for (double x = kSampleStep / 2; x < kArtworkSide; x += kSampleStep) {
        const ColorClass c = artwork_class({x, y});
        if (c != ColorClass::other)
          s.push_back({{x, y}, c, disc_at({x, y})});
      }
    return s;
  }();
  return samples;
}

std::optional<cv::Vec3d> solve3(const cv::Matx33d &A, const cv::Vec3d &b)
{
  cv::Vec3d x;
  if (!cv::solve(A, b, x, cv::DECOMP_LU))
    return std::nullopt;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(x[k]))
      return std::nullopt;
  return x;
}

/// The three-disc homography from centres already corrected for the perspective bias.
std::optional<cv::Matx33d> three_disc_homography(const std::array<cv::Point2d, 3> &centres,
                                                 const std::array<double, 3> &areas,
                                                 const std::array<cv::Point2d, 3> &artwork)
{
  // Centred and scaled coordinates keep the 3x3 systems well conditioned.
  cv::Point2d a_mean(0, 0), i_mean(0, 0);
  for (int k = 0; k < 3; ++k) {
    a_mean += artwork[k] / 3.0;
    i_mean += centres[k] / 3.0;
  }
  const double a_scale = 100.0, i_scale = 100.0;
  cv::Matx33d plane, affine;
  cv::Vec3d minus_one(-1, -1, -1);
  std::array<cv::Point2d, 3> X, x;
  for (int k = 0; k < 3; ++k) {
    if (!(areas[k] > 0.0))
      return std::nullopt;
    X[k] = (artwork[k] - a_mean) / a_scale;
    x[k] = (centres[k] - i_mean) / i_scale;
    // w_k = g1 X + g2 Y + 1 = s * area^(-1/3)
    plane(k, 0) = X[k].x;
    plane(k, 1) = X[k].y;
    plane(k, 2) = -std::cbrt(1.0 / areas[k]);
    affine(k, 0) = X[k].x;
    affine(k, 1) = X[k].y;
    affine(k, 2) = 1.0;
  }
  const std::optional<cv::Vec3d> g = solve3(plane, minus_one);
  if (!g)
    return std::nullopt;
  cv::Vec3d wx, wy;
  for (int k = 0; k < 3; ++k) {
    const double w = (*g)[0] * X[k].x + (*g)[1] * X[k].y + 1.0;
    if (!(w > 0.0))
      return std::nullopt;
    wx[k] = w * x[k].x;
    wy[k] = w * x[k].y;
  }
  const std::optional<cv::Vec3d> row_u = solve3(affine, wx), row_v = solve3(affine, wy);
  if (!row_u || !row_v)
    return std::nullopt;
  const cv::Matx33d normalised((*row_u)[0], (*row_u)[1], (*row_u)[2], (*row_v)[0], (*row_v)[1], (*row_v)[2], (*g)[0],
                               (*g)[1], 1.0);
  const cv::Matx33d to_artwork(1.0 / a_scale, 0, -a_mean.x / a_scale, 0, 1.0 / a_scale, -a_mean.y / a_scale, 0, 0, 1);
  const cv::Matx33d from_image(i_scale, 0, i_mean.x, 0, i_scale, i_mean.y, 0, 0, 1);
  cv::Matx33d H = from_image * normalised * to_artwork;
  if (!(std::abs(H(2, 2)) > 1e-12))
    return std::nullopt;
  H *= 1.0 / H(2, 2);
  // A plate seen from the front keeps the artwork's orientation.
  if (!(cv::determinant(cv::Matx22d(H(0, 0), H(0, 1), H(1, 0), H(1, 1))) > 0.0))
    return std::nullopt;
  return H;
}

}  // namespace

std::optional<MarkerFit> fit_three_discs(const std::array<DiscMatch, 3> &discs, bool correct_perspective)
{
  std::array<cv::Point2d, 3> centres, artwork;
  std::array<double, 3> areas{};
  for (int k = 0; k < 3; ++k) {
    centres[k] = discs[k].disc.centre;
    areas[k] = discs[k].disc.area;
    artwork[k] = kArtworkPoints[static_cast<std::size_t>(discs[k].artwork_index)];
  }
  std::optional<cv::Matx33d> H = three_disc_homography(centres, areas, artwork);
  for (int round = 0; round < (correct_perspective ? 2 : 0) && H; ++round) {
    std::array<cv::Point2d, 3> corrected;
    for (int k = 0; k < 3; ++k)
      corrected[k] = discs[k].disc.centre - (project_circle(*H, artwork[k], kDiscRadius).centre - apply(*H, artwork[k]));
    H = three_disc_homography(corrected, areas, artwork);
  }
  if (!H)
    return std::nullopt;
  return marker_fit(*H);
}

double leave_one_out_residual(const std::array<DiscBlob, 4> &ordered, bool correct_perspective)
{
  double worst = 0.0;
  for (int left_out = 0; left_out < 4; ++left_out) {
    std::array<DiscMatch, 3> others;
    for (int k = 0, n = 0; k < 4; ++k)
      if (k != left_out)
        others[static_cast<std::size_t>(n++)] = {ordered[static_cast<std::size_t>(k)], k};
    const std::optional<MarkerFit> fit = fit_three_discs(others, correct_perspective);
    if (!fit)
      return INFINITY;
    const cv::Point2d predicted =
        project_circle(fit->artwork_to_image, kArtworkPoints[static_cast<std::size_t>(left_out)], kDiscRadius).centre;
    worst = std::max(worst, cv::norm(predicted - ordered[static_cast<std::size_t>(left_out)].centre));
  }
  return worst;
}

AppearanceScore appearance(const cv::Mat &image, const cv::Matx33d &H, const ColorClassifier &classify)
{
  AppearanceScore score;
  for (const Sample &s : appearance_samples()) {
    const cv::Point2d p = apply(H, s.at);
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || x < 0 || y < 0 || x >= image.cols || y >= image.rows) {
      ++score.outside;
      continue;
    }
    const ColorClass seen = classify(image.at<cv::Vec3b>(y, x));
    const bool disagrees = seen != s.expected && seen != ColorClass::other;
    if (seen == s.expected)
      ++score.agree;
    else if (seen == ColorClass::other)
      ++score.unknown;
    else
      ++score.disagree;
    if (s.disc >= 0) {
      ++score.disc_samples[static_cast<std::size_t>(s.disc)];
      score.disc_disagree[static_cast<std::size_t>(s.disc)] += disagrees ? 1 : 0;
    }
  }
  return score;
}

bool plausible_plate(const cv::Matx33d &H)
{
  const std::array<cv::Point2d, 4> corners = plate_corners_in_artwork();
  std::array<cv::Point2d, 4> image;
  for (int k = 0; k < 4; ++k) {
    const cv::Vec3d q = H * cv::Vec3d(corners[k].x, corners[k].y, 1.0);
    if (!(q[2] > 0.0))
      return false;
    image[k] = {q[0] / q[2], q[1] / q[2]};
  }
  const double sin_min = std::sin(25.0 * CV_PI / 180.0);
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d ab = image[(k + 1) % 4] - image[k], bc = image[(k + 2) % 4] - image[(k + 1) % 4];
    const double lab = cv::norm(ab), lbc = cv::norm(bc);
    // With y down, the artwork's clockwise corners turn clockwise: a positive cross product.
    if (!(lab > 0.0 && lbc > 0.0) || ab.x * bc.y - ab.y * bc.x < sin_min * lab * lbc)
      return false;
  }
  return true;
}

namespace {

/// A correspondence of the refinement: a disc centre is measured to a tenth of a pixel, a
/// corner (two edge lines, each shifted a little by blur under the camera's gamma) to about a
/// pixel; the least-squares fit weighs them so.
struct Correspondence {
  cv::Point2d artwork, image;
  bool disc = false;
};
constexpr int kDiscWeight = 8;
/// Largest disagreement (px) of a disc and of a corner with the fitted homography.
constexpr double kMaxDiscResidualPx = 0.5;
constexpr double kMaxCornerResidualPx = 1.0;
/// At least this many correspondences, of which all four corners, must agree: the corners
/// pin the perspective that the discs leave loose (with three, an extrapolated point was off
/// by 2 px on the occluder set), and six correspondences leave four equations to check the fit by.
constexpr std::size_t kMinCorrespondences = 6;
constexpr std::size_t kMinCorners = 4;

/// Fits H to the correspondences, dropping the worst (relative to its tolerance) while one
/// is off and enough remain.
std::optional<cv::Matx33d> consistent_homography(std::vector<Correspondence> pairs)
{
  while (pairs.size() >= kMinCorrespondences) {
    std::vector<cv::Point2d> artwork, image;
    std::size_t corners = 0;
    for (const Correspondence &c : pairs) {
      corners += c.disc ? 0 : 1;
      for (int k = 0; k < (c.disc ? kDiscWeight : 1); ++k) {
        artwork.push_back(c.artwork);
        image.push_back(c.image);
      }
    }
    if (corners < kMinCorners)
      return std::nullopt;
    const cv::Mat h = cv::findHomography(artwork, image, 0);
    if (h.empty())
      return std::nullopt;
    const cv::Matx33d H(h);
    std::size_t worst = 0;
    double worst_ratio = 0.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const double ratio = cv::norm(apply(H, pairs[k].artwork) - pairs[k].image) /
                           (pairs[k].disc ? kMaxDiscResidualPx : kMaxCornerResidualPx);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = k;
      }
    }
    if (worst_ratio <= 1.0)
      return H;
    pairs.erase(pairs.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  return std::nullopt;
}

/// The plate's size in the image (px): its longest side under H.
double plate_side_px(const cv::Matx33d &H)
{
  const std::array<cv::Point2d, 4> corners = plate_corners_in_artwork();
  double side = 0.0;
  for (int k = 0; k < 4; ++k)
    side = std::max(side, cv::norm(apply(H, corners[(k + 1) % 4]) - apply(H, corners[k])));
  return side;
}

}  // namespace

std::optional<MarkerFit> refine_with_plate_corners(const cv::Mat &image, const MarkerFit &fit,
                                                   const std::vector<DiscMatch> &discs, const ColorClassifier &classify,
                                                   bool correct_perspective)
{
  cv::Matx33d H = fit.artwork_to_image;
  // The first search covers the three-disc model's error at the corners; the second, from
  // the refined homography, only the measurement's.
  const double searches[2] = {std::max(8.0, 0.08 * plate_side_px(H)), 5.0};
  for (const double search : searches) {
    std::vector<Correspondence> pairs;
    for (const DiscMatch &d : discs) {
      const cv::Point2d centre = kArtworkPoints[static_cast<std::size_t>(d.artwork_index)];
      const cv::Point2d bias =
          correct_perspective ? project_circle(H, centre, kDiscRadius).centre - apply(H, centre) : cv::Point2d(0, 0);
      pairs.push_back({centre, d.disc.centre - bias, true});
    }
    const std::array<std::optional<cv::Point2d>, 4> corners = measure_plate_corners(image, H, search, classify);
    const std::array<cv::Point2d, 4> artwork_corners = plate_corners_in_artwork();
    for (int k = 0; k < 4; ++k)
      if (corners[k])
        pairs.push_back({artwork_corners[k], *corners[k], false});
    const std::optional<cv::Matx33d> refined = consistent_homography(pairs);
    if (!refined)
      return std::nullopt;
    H = *refined * (1.0 / (*refined)(2, 2));
  }
  return marker_fit(H);
}

double plate_fraction_in_view(const cv::Matx33d &H, const cv::Size &size)
{
  std::vector<cv::Point2f> plate;
  for (const cv::Point2d &corner : {cv::Point2d(-0.5, -0.5), cv::Point2d(kArtworkSide - 0.5, -0.5),
                                    cv::Point2d(kArtworkSide - 0.5, kArtworkSide - 0.5),
                                    cv::Point2d(-0.5, kArtworkSide - 0.5)}) {
    const cv::Vec3d q = H * cv::Vec3d(corner.x, corner.y, 1.0);
    if (!(q[2] > 0.0))
      return 0.0;  // part of the plate behind the camera: not a view the detector reports
    plate.emplace_back(static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2]));
  }
  return share_in_image(plate, size);
}

}  // namespace vservo::color_marker
