// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/StripeCandidates.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <opencv2/imgproc.hpp>

#include <vservo/core/Statistics.h>
#include <vservo/features/linegrid/WeightedScatter.h>

namespace vservo {
namespace {

constexpr int kAngleBins = 180;
// Each pixel votes for its own orientation +- this many 1-degree bins.
constexpr int kAngleWindow = 2;
// Below this coherence the structure tensor has no dominant direction (blob interiors, corners).
constexpr float kMinCoherence = 0.5f;
// Half side of the window over which the structure tensor is summed.
constexpr int kTensorRadius = 2;
// Spacing (full-resolution px) of the places where a stripe's contrast is measured.
constexpr double kContrastSpacing = 8.0;
// At most this many rounds of line fit and support trim (settle, below).
constexpr int kSettleRounds = 4;

// How one search reads its pyramid level.
struct SearchSettings {
  int level;
  int kernel;
  double threshold;     ///< black-hat grey levels
  double min_contrast;  ///< of the trimmed support, full resolution
  double min_length;    ///< of the trimmed support, full-resolution px
  bool wide;
};

// Level `level` of the frame's halving pyramid (0: the frame itself), built on demand: the
// wide search's level continues from the thin search's. Each halving first drops an odd last
// row or column, so that search pixel (i, j) covers exactly full pixels [s*i, s*i + s), s = 2^level.
const cv::Mat &pyramid_level(const cv::Mat &grey, int level, StripeSearchBuffers &buffers)
{
  if (static_cast<int>(buffers.pyramid.size()) < level)
    buffers.pyramid.resize(level);
  for (int k = buffers.pyramid_levels; k < level; ++k) {
    const cv::Mat &finer = k == 0 ? grey : buffers.pyramid[k - 1];
    const cv::Mat even = finer(cv::Rect(0, 0, finer.cols & ~1, finer.rows & ~1));
    // Halving with bilinear interpolation samples midway between two pixels: an exact 2 x 2
    // average, like INTER_AREA, at a third of its cost.
    cv::resize(even, buffers.pyramid[k], cv::Size(even.cols / 2, even.rows / 2), 0.0, 0.0, cv::INTER_LINEAR);
  }
  buffers.pyramid_levels = std::max(buffers.pyramid_levels, level);
  return level == 0 ? grey : buffers.pyramid[level - 1];
}

void search_images(const cv::Mat &small, int kernel_size, double threshold, StripeSearchBuffers::Level &images)
{
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(kernel_size, kernel_size));
  cv::morphologyEx(small, images.blackhat, cv::MORPH_BLACKHAT, kernel);
  cv::threshold(images.blackhat, images.mask, threshold, 255, cv::THRESH_BINARY);
  cv::dilate(images.mask, images.support, cv::Mat());
}

struct HoughPeak {
  int angle_bin;
  int rho;  ///< signed distance from the origin, search pixels
  int votes;
};

// A Hough transform in which every mask pixel votes only near the normal direction of its
// structure tensor (black-hat gradients summed over a 5 x 5 window): a few bins instead of
// all 180, which keeps it fast on cluttered frames.
const cv::Mat &oriented_votes(StripeSearchBuffers::Level &images, int &rho_max)
{
  rho_max = static_cast<int>(std::ceil(std::hypot(images.mask.cols, images.mask.rows)));
  std::vector<float> cosines(kAngleBins), sines(kAngleBins);
  for (int b = 0; b < kAngleBins; ++b) {
    cosines[b] = static_cast<float>(std::cos(b * CV_PI / kAngleBins));
    sines[b] = static_cast<float>(std::sin(b * CV_PI / kAngleBins));
  }
  cv::Sobel(images.blackhat, images.gx, CV_32F, 1, 0, 3);
  cv::Sobel(images.blackhat, images.gy, CV_32F, 0, 1, 3);
  // The window sums as a separable filter: boxFilter sums 32-bit floats in doubles, three
  // times slower.
  const cv::Mat ones = cv::Mat::ones(2 * kTensorRadius + 1, 1, CV_32F);
  const auto window_sum = [&](const cv::Mat &a, const cv::Mat &b, cv::Mat &sum) {
    cv::multiply(a, b, images.product);
    cv::sepFilter2D(images.product, sum, CV_32F, ones, ones);
  };
  window_sum(images.gx, images.gx, images.jxx);
  window_sum(images.gx, images.gy, images.jxy);
  window_sum(images.gy, images.gy, images.jyy);
  const cv::Mat &jxx = images.jxx, &jxy = images.jxy, &jyy = images.jyy;
  cv::Mat &votes = images.votes;
  votes.create(kAngleBins, 2 * rho_max + 1, CV_32S);
  std::fill_n(votes.ptr<int>(), votes.total(), 0);  // create() gives a continuous matrix
  for (int y = 0; y < images.mask.rows; ++y) {
    const uchar *m = images.mask.ptr<uchar>(y);
    const float *xx = jxx.ptr<float>(y), *xy = jxy.ptr<float>(y), *yy = jyy.ptr<float>(y);
    for (int x = 0; x < images.mask.cols; ++x) {
      if (!m[x])
        continue;
      const float trace = xx[x] + yy[x], diff = xx[x] - yy[x];
      if (trace <= 0.0f || std::sqrt(diff * diff + 4.0f * xy[x] * xy[x]) < kMinCoherence * trace)
        continue;
      // Half the angle of (diff, 2 jxy) is the gradient's direction = the stripe's normal;
      // fastAtan2 (degrees, about 0.3 deg accurate) is far below the 1-degree bins.
      const float degrees = 0.5f * cv::fastAtan2(2.0f * xy[x], diff);  // [0, 180)
      const int centre = cvRound(degrees * kAngleBins / 180.0f);
      for (int b = centre - kAngleWindow; b <= centre + kAngleWindow; ++b) {
        const int bin = (b + kAngleBins) % kAngleBins;
        const int rho = cvRound(x * cosines[bin] + y * sines[bin]);
        ++votes.at<int>(bin, rho + rho_max);
      }
    }
  }
  return votes;
}

// Local maxima over +-2 bins in angle and rho with at least min_votes, strongest first (the
// angle wraps with rho -> -rho, which the search ignores: a line at exactly 0 deg may then
// give two peaks, merged later as duplicates).
std::vector<HoughPeak> hough_peaks(const cv::Mat &votes, int rho_max, int min_votes, std::size_t max_peaks)
{
  std::vector<HoughPeak> peaks;
  for (int b = 0; b < votes.rows; ++b) {
    const int *row = votes.ptr<int>(b);
    for (int r = 0; r < votes.cols; ++r) {
      const int v = row[r];
      if (v < min_votes)
        continue;
      bool maximum = true;
      for (int db = -2; db <= 2 && maximum; ++db) {
        const int nb = b + db;
        if (nb < 0 || nb >= votes.rows)
          continue;
        const int *other = votes.ptr<int>(nb);
        for (int dr = -2; dr <= 2; ++dr) {
          const int nr = r + dr;
          if ((db == 0 && dr == 0) || nr < 0 || nr >= votes.cols)
            continue;
          // Ties go to the first cell in scan order.
          if (other[nr] > v || (other[nr] == v && (db < 0 || (db == 0 && dr < 0)))) {
            maximum = false;
            break;
          }
        }
      }
      if (maximum)
        peaks.push_back({b, r - rho_max, v});
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](const HoughPeak &a, const HoughPeak &b) { return a.votes > b.votes; });
  if (peaks.size() > max_peaks)
    peaks.resize(max_peaks);
  return peaks;
}

bool set_at(const cv::Mat &mask, const cv::Point2d &p)
{
  const int x = cvRound(p.x), y = cvRound(p.y);
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.ptr<uchar>(y)[x] != 0;
}

// The parameter range [t0, t1] of origin + t * direction inside the image (slab clipping).
bool clip_to_image(const cv::Point2d &origin, const cv::Point2d &direction, const cv::Size &size, double &t0,
                   double &t1)
{
  t0 = -1e9;
  t1 = 1e9;
  const double lo[2] = {0.0, 0.0}, hi[2] = {size.width - 1.0, size.height - 1.0};
  const double o[2] = {origin.x, origin.y}, d[2] = {direction.x, direction.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis])
        return false;
      continue;
    }
    double a = (lo[axis] - o[axis]) / d[axis], b = (hi[axis] - o[axis]) / d[axis];
    if (a > b)
      std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// The longest stretch of the line whose gaps in the support are at most max_gap; begin > end when none.
std::pair<double, double> longest_support(const cv::Mat &support, const cv::Point2d &origin,
                                          const cv::Point2d &direction, double max_gap)
{
  double t0 = 0.0, t1 = 0.0;
  if (!clip_to_image(origin, direction, support.size(), t0, t1))
    return {1.0, 0.0};
  double best_begin = 1.0, best_end = 0.0, run_begin = 0.0, last_hit = 0.0;
  bool in_run = false;
  for (double t = std::ceil(t0); t <= t1; t += 1.0) {
    if (!set_at(support, origin + t * direction))
      continue;
    if (!in_run || t - last_hit > max_gap + 1.0) {
      run_begin = t;
      in_run = true;
    }
    last_hit = t;
    if (last_hit - run_begin > best_end - best_begin) {
      best_begin = run_begin;
      best_end = last_hit;
    }
  }
  return {best_begin, best_end};
}

// Measures the mask's extent across the line at a few places: the stripe's centre offset
// (along `normal`) and width, in search pixels. False when too few places have a run.
bool stripe_profile(const cv::Mat &mask, const StripeCandidate &line, const cv::Point2d &normal, int max_width,
                    double &centre_offset, double &width)
{
  constexpr int kPlaces = 9;
  std::vector<double> centres, widths;
  for (int k = 0; k < kPlaces; ++k) {
    const cv::Point2d p = line.at(line.begin + (k + 0.5) * line.length() / kPlaces);
    int seed = 0;
    bool seeded = false;
    for (const int u : {0, -1, 1, -2, 2})
      if (set_at(mask, p + u * normal)) {
        seed = u;
        seeded = true;
        break;
      }
    if (!seeded)
      continue;
    int lo = seed, hi = seed;
    while (hi - lo <= max_width && set_at(mask, p + (lo - 1) * normal))
      --lo;
    while (hi - lo <= max_width && set_at(mask, p + (hi + 1) * normal))
      ++hi;
    if (hi - lo > max_width)
      continue;  // ran along a crossing stripe or into a dark region
    centres.push_back(0.5 * (lo + hi));
    widths.push_back(hi - lo + 1.0);
  }
  if (centres.size() < 3)
    return false;
  centre_offset = median(centres);
  width = median(widths);
  return true;
}

// Re-fits the line to the black-hat pixels of its band (weighted principal axis): the Hough
// peak is quantised to 1 degree and 1 search pixel, this is good to a fraction of a pixel,
// which the appearance test's small search window relies on.
void fit_to_band(const cv::Mat &blackhat, double threshold, StripeCandidate &line)
{
  const cv::Point2d normal(-line.direction.y, line.direction.x);
  const double half = 0.5 * line.width + 1.0;
  WeightedScatter scatter;
  for (double t = line.begin; t <= line.end; t += 2.0)
    for (double u = -half; u <= half; u += 1.0) {
      const cv::Point2d p = line.at(t) + u * normal;
      const int x = cvRound(p.x), y = cvRound(p.y);
      if (x < 0 || y < 0 || x >= blackhat.cols || y >= blackhat.rows)
        continue;
      const double w = blackhat.ptr<uchar>(y)[x] - threshold;
      if (w > 0.0)
        scatter.add(x, y, w);
    }
  if (scatter.empty())
    return;
  const cv::Point2d mean = scatter.mean();
  cv::Point2d direction = scatter.axis();
  if (direction.dot(line.direction) < 0.0)
    direction = -direction;
  // Keep the support's ends where they were along the new line.
  const double shift = (mean - line.origin).dot(line.direction);
  line.origin = mean;
  line.direction = direction;
  line.begin -= shift;
  line.end -= shift;
}

// How much darker the stripe is than the image on both sides of it at t, (side - stripe) /
// side, at full resolution: the darker side against the darkest grey across the stripe. Dark
// bands between objects have a darker or unequal side; the marker's stripes lie on white plate.
std::optional<double> contrast_at(const cv::Mat &grey, const StripeCandidate &line, double t)
{
  const cv::Point2d normal(-line.direction.y, line.direction.x);
  const double half = 0.5 * line.width + 1.0, side = 0.5 * line.width + std::max(3.0, 0.25 * line.width);
  const auto at = [&](const cv::Point2d &p, double &value) {
    const int x = cvRound(p.x), y = cvRound(p.y);
    if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows)
      return false;
    value = grey.ptr<uchar>(y)[x];
    return true;
  };
  const cv::Point2d p = line.at(t);
  double left = 0.0, right = 0.0, dark = 255.0, value = 0.0;
  if (!at(p - side * normal, left) || !at(p + side * normal, right))
    return std::nullopt;
  for (double u = -half; u <= half; u += std::max(1.0, 0.125 * line.width))
    if (at(p + u * normal, value))
      dark = std::min(dark, value);
  const double plate = std::min(left, right);
  return (plate - dark) / std::max(plate, 1.0);
}

// Trims the support to its longest stretch that is dark between brighter sides (contrast >=
// min_contrast), bridging failing stretches up to twice the support gap
// (crossing stripes, glare), and sets the contrast to the median over that stretch. A line
// of the plate continues into the background in the mask where dark clutter lines up with it;
// without the trim that part would lower the line's contrast below the threshold.
// False when the stretch is shorter than min_length.
bool trim_to_contrast(const cv::Mat &grey, StripeCandidate &line, double min_contrast, double min_length,
                      const LineGridParams &params)
{
  const int places = std::max(2, static_cast<int>(line.length() / kContrastSpacing));
  const double step = line.length() / places;
  std::vector<double> t(places + 1), contrast(places + 1, -1.0);
  for (int k = 0; k <= places; ++k) {
    t[k] = line.begin + k * step;
    contrast[k] = contrast_at(grey, line, t[k]).value_or(-1.0);
  }
  const double max_bridge = 2.0 * params.max_line_gap;
  int best_first = -1, best_last = -1, first = -1, last = -1;
  for (int k = 0; k <= places; ++k) {
    if (contrast[k] < min_contrast)
      continue;
    if (first < 0 || t[k] - t[last] > max_bridge)
      first = k;
    last = k;
    if (best_first < 0 || t[last] - t[first] > t[best_last] - t[best_first]) {
      best_first = first;
      best_last = last;
    }
  }
  if (best_first < 0 || t[best_last] - t[best_first] < min_length)
    return false;
  line.begin = t[best_first];
  line.end = t[best_last];
  line.contrast = median(std::vector<double>(contrast.begin() + best_first, contrast.begin() + best_last + 1));
  return true;
}

// A line of the search image (downsampled `scale` times) in full-resolution pixels.
StripeCandidate at_full_resolution(StripeCandidate line, double scale)
{
  // Search pixel (i, j) averages full pixels [scale*i, scale*i + scale): its centre is at
  // scale*(i + 0.5) - 0.5 in full-resolution coordinates.
  line.origin = (line.origin + cv::Point2d(0.5, 0.5)) * scale - cv::Point2d(0.5, 0.5);
  line.begin *= scale;
  line.end *= scale;
  line.width *= scale;
  return line;
}

// Fits the line (search pixels, downsampled `scale` times) to its band and trims its support
// to the stretch that is dark between brighter sides, in turns, until the trim no longer
// changes the support. The Hough peaks of a wide bar spread over a few degrees, and a peak
// that runs diagonally through the bar picks up clutter beyond the plate as support; each
// round moves it towards the bar's axis and the clutter out of its support. False when too
// little support is left.
bool settle(const cv::Mat &grey, const cv::Mat &blackhat, double scale, const SearchSettings &search,
            const LineGridParams &params, StripeCandidate &line)
{
  for (int round = 0; round < kSettleRounds; ++round) {
    fit_to_band(blackhat, search.threshold, line);
    StripeCandidate full = at_full_resolution(line, scale);
    if (!trim_to_contrast(grey, full, search.min_contrast, search.min_length, params))
      return false;
    const bool unchanged = std::abs(full.begin / scale - line.begin) < 1.0 && std::abs(full.end / scale - line.end) < 1.0;
    line.begin = full.begin / scale;
    line.end = full.end / scale;
    line.contrast = full.contrast;
    if (unchanged)
      return true;
  }
  fit_to_band(blackhat, search.threshold, line);
  return true;
}

// The stripes of one pyramid level, in full-resolution pixels.
std::vector<StripeCandidate> stripes_at_level(const cv::Mat &grey, const SearchSettings &search, std::size_t max_peaks,
                                              const LineGridParams &params, StripeSearchBuffers &buffers)
{
  const int level = search.level, kernel = search.kernel;
  const bool wide = search.wide;
  // Too small an image has no room for a stripe at this level (and would downsample to nothing).
  if ((grey.cols >> level) <= kernel || (grey.rows >> level) <= kernel)
    return {};
  StripeSearchBuffers::Level &images = wide ? buffers.wide : buffers.thin;
  search_images(pyramid_level(grey, level, buffers), kernel, search.threshold, images);
  const double scale = 1 << level;
  const double min_length = search.min_length / scale, max_gap = params.max_line_gap / scale;
  int rho_max = 0;
  const cv::Mat &votes = oriented_votes(images, rho_max);

  std::vector<StripeCandidate> found;
  for (const HoughPeak &peak : hough_peaks(votes, rho_max, static_cast<int>(0.5 * min_length), max_peaks)) {
    const double angle = peak.angle_bin * CV_PI / kAngleBins;
    const cv::Point2d normal(std::cos(angle), std::sin(angle));
    StripeCandidate line;
    line.wide = wide;
    line.direction = cv::Point2d(-normal.y, normal.x);
    line.origin = peak.rho * normal;
    std::tie(line.begin, line.end) = longest_support(images.support, line.origin, line.direction, max_gap);
    if (line.length() < min_length)
      continue;
    double offset = 0.0;
    if (!stripe_profile(images.mask, line, normal, kernel, offset, line.width))
      continue;
    line.origin += offset * normal;
    if (settle(grey, images.blackhat, scale, search, params, line))
      found.push_back(at_full_resolution(line, scale));
  }
  return found;
}

bool duplicate_of(const StripeCandidate &kept, const StripeCandidate &other)
{
  if (std::abs(kept.direction.dot(other.direction)) < std::cos(3.0 * CV_PI / 180.0))
    return false;
  const cv::Point2d normal(-kept.direction.y, kept.direction.x);
  const cv::Point2d middle = other.at(0.5 * (other.begin + other.end));
  const double distance = std::abs((middle - kept.origin).dot(normal));
  if (distance > std::max(1.5, 0.25 * (kept.width + other.width)))
    return false;
  const double t = (middle - kept.origin).dot(kept.direction);
  return t > kept.begin - 0.5 * other.length() && t < kept.end + 0.5 * other.length();
}

// The thin searches with each of `thin`'s settings, then the wide one (stripes at least
// `min_length` long) when it is on.
std::vector<StripeCandidate> search_stripes(const cv::Mat &grey, const std::vector<SearchSettings> &thin,
                                            double min_length, const LineGridParams &params,
                                            StripeSearchBuffers &buffers)
{
  CV_Assert(grey.type() == CV_8UC1);
  buffers.pyramid_levels = 0;  // a new frame
  std::vector<StripeCandidate> stripes;
  // Strongest first: length times contrast, so that a long band of background between two
  // objects ranks below the marker's black-on-white stripes.
  const auto add_strongest = [&](std::vector<StripeCandidate> found, std::size_t count) {
    std::stable_sort(found.begin(), found.end(), [](const StripeCandidate &a, const StripeCandidate &b) {
      return a.length() * a.contrast > b.length() * b.contrast;
    });
    const std::size_t limit = stripes.size() + count;
    for (const StripeCandidate &candidate : found) {
      if (stripes.size() == limit)
        break;
      // A wide stripe may coincide with a thin candidate (a foreshortened bar passes both
      // searches): only candidates of the same search are duplicates.
      if (std::none_of(stripes.begin(), stripes.end(), [&](const StripeCandidate &kept) {
            return kept.wide == candidate.wide && duplicate_of(kept, candidate);
          }))
        stripes.push_back(candidate);
    }
  };
  for (const SearchSettings &settings : thin)
    add_strongest(stripes_at_level(grey, settings, 2 * params.max_lines, params, buffers), params.max_lines);
  if (params.wide_search_level > 0) {
    const SearchSettings wide{params.wide_search_level, params.wide_blackhat_kernel, params.blackhat_threshold,
                              params.min_stripe_contrast, min_length, true};
    add_strongest(stripes_at_level(grey, wide, 3 * params.max_wide_lines, params, buffers), params.max_wide_lines);
  }
  return stripes;
}

}  // namespace

std::vector<StripeCandidate> find_stripe_candidates(const cv::Mat &grey, const LineGridParams &params,
                                                    StripeSearchBuffers &buffers)
{
  return search_stripes(grey,
                        {{params.search_level, params.blackhat_kernel, params.blackhat_threshold,
                          params.min_stripe_contrast, params.min_line_length, false}},
                        params.min_line_length, params, buffers);
}

std::vector<StripeCandidate> find_robust_stripe_candidates(const cv::Mat &grey, const LineGridParams &params,
                                                            StripeSearchBuffers &buffers)
{
  const double length = params.robust_min_line_length;
  return search_stripes(grey,
                        {{params.search_level, params.blackhat_kernel, params.blackhat_threshold,
                          params.min_stripe_contrast, length, false},
                         {params.search_level, params.blur_blackhat_kernel, params.blur_blackhat_threshold,
                          params.blur_min_stripe_contrast, length, false}},
                        length, params, buffers);
}

}  // namespace vservo
