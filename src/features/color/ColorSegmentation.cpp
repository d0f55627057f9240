// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorSegmentation.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vservo {
namespace {

int fixed_point(double ratio) { return static_cast<int>(std::lround(ratio * 256.0)); }

/// First sampled column/row of `image` such that the samples fall on multiples of `step` in
/// the coordinates of the image `image` may be a region of.
cv::Point grid_origin(const cv::Mat &image, int step)
{
  cv::Size whole;
  cv::Point offset;
  image.locateROI(whole, offset);
  return {(step - offset.x % step) % step, (step - offset.y % step) % step};
}

struct Moments {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
};

/// Turns the connected components of a coarse mask into blobs in full-resolution pixels and
/// keeps those with a disc's area and shape.
void append_disc_shaped_blobs(const cv::Mat &mask, DiscColor color, const cv::Point &origin, int step,
                              const ColorMarkerParams &params, std::vector<DiscBlob> &blobs)
{
  // Labels only, moments in one pass of our own: OpenCV's WithStats variant costs ten times
  // more on these small masks than labelling itself.
  cv::Mat labels;
  const int count = cv::connectedComponents(mask, labels, 8, CV_32S, cv::CCL_SAUF);
  std::vector<Moments> moments(static_cast<std::size_t>(count));
  for (int i = 0; i < labels.rows; ++i) {
    const int *row = labels.ptr<int>(i);
    for (int j = 0; j < labels.cols; ++j) {
      if (row[j] == 0)
        continue;
      Moments &m = moments[static_cast<std::size_t>(row[j])];
      m.n += 1;
      m.sx += j;
      m.sy += i;
      m.sxx += static_cast<double>(j) * j;
      m.sxy += static_cast<double>(j) * i;
      m.syy += static_cast<double>(i) * i;
    }
  }
  const double cell = static_cast<double>(step) * step;
  for (std::size_t k = 1; k < moments.size(); ++k) {
    const Moments &m = moments[k];
    const double area = m.n * cell;
    if (area < params.min_disc_area || area > params.max_disc_area)
      continue;
    const double mx = m.sx / m.n, my = m.sy / m.n;
    DiscBlob blob;
    blob.color = color;
    blob.area = area;
    blob.centre = cv::Point2d(origin.x + step * mx, origin.y + step * my);
    // The 1/12 term is the variance one sample cell stands for: without it small blobs look too thin.
    const double quantisation = 1.0 / 12.0;
    blob.covariance = cv::Matx22d(m.sxx / m.n - mx * mx + quantisation, m.sxy / m.n - mx * my,
                                  m.sxy / m.n - mx * my, m.syy / m.n - my * my + quantisation) *
                      cell;
    const double fill = area / (4.0 * CV_PI * std::sqrt(cv::determinant(blob.covariance)));
    if (axis_ratio(blob.covariance) < params.min_axis_ratio || fill < params.min_fill || fill > params.max_fill)
      continue;
    blobs.push_back(blob);
  }
}

}  // namespace

ColorClassifier::ColorClassifier(const ColorMarkerParams &p)
    : min_level_(p.min_level), red_g_(fixed_point(p.red_over_green)), red_b_(fixed_point(p.red_over_blue)),
      blue_g_(fixed_point(p.blue_over_green)), blue_r_(fixed_point(p.blue_over_red)),
      plate_r_(fixed_point(p.plate_green_over_red)), plate_b_(fixed_point(p.plate_green_over_blue))
{
}

double plate_fraction(const cv::Mat &image, const std::vector<cv::Point2d> &points, const ColorClassifier &classify)
{
  int plate = 0;
  for (const cv::Point2d &p : points) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x >= 0 && y >= 0 && x < image.cols && y < image.rows && classify(image.at<cv::Vec3b>(y, x)) == ColorClass::plate)
      ++plate;
  }
  return points.empty() ? 0.0 : static_cast<double>(plate) / static_cast<double>(points.size());
}

std::vector<DiscBlob> find_disc_blobs(const cv::Mat &image, const ColorMarkerParams &params)
{
  CV_Assert(image.type() == CV_8UC3);
  const int step = params.scan_step;
  const cv::Point origin = grid_origin(image, step);
  const int cols = (image.cols - origin.x + step - 1) / step;
  const int rows = (image.rows - origin.y + step - 1) / step;
  if (cols < 3 || rows < 3)
    return {};

  // Subsampled scan: the discs cover many samples, so 1/16 of the pixels suffice to find
  // them; full resolution is used later only around each disc.
  const ColorClassifier classify(params);
  cv::Mat red(rows, cols, CV_8U), blue(rows, cols, CV_8U);
  for (int i = 0; i < rows; ++i) {
    const cv::Vec3b *pixels = image.ptr<cv::Vec3b>(origin.y + i * step) + origin.x;
    uchar *red_row = red.ptr<uchar>(i), *blue_row = blue.ptr<uchar>(i);
    for (int j = 0; j < cols; ++j) {
      const ColorClass c = classify(pixels[j * step]);
      red_row[j] = c == ColorClass::red ? 255 : 0;
      blue_row[j] = c == ColorClass::blue ? 255 : 0;
    }
  }

  std::vector<DiscBlob> shaped;
  append_disc_shaped_blobs(red, DiscColor::red, origin, step, params, shaped);
  append_disc_shaped_blobs(blue, DiscColor::blue, origin, step, params, shaped);

  // The plate test: red and blue things elsewhere in the scene (toys, the robot's blue
  // joints) are not surrounded by the green plate.
  std::vector<DiscBlob> on_plate;
  for (const DiscBlob &blob : shaped)
    if (plate_fraction(image, ellipse_ring(blob, params.ring_scale, 24), classify) >= params.min_ring_plate_fraction)
      on_plate.push_back(blob);
  return on_plate;
}

}  // namespace vservo
