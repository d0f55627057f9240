// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/TextureMarkerDetector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/core/ImageInput.h>
#include <vservo/features/MarkerDetection.h>
#include <vservo/features/texture/TextureMarkerLayout.h>
#include <vservo/features/texture/TiltedViews.h>

namespace vservo {
namespace {

/// Below this many keypoints on the reference no homography could pass min_inliers reliably.
constexpr std::size_t kMinReferenceKeypoints = 40;
/// ORB pyramid levels of the frame: the reference's eight (down to 1/3.6) already cover
/// plates smaller than the artwork; two more cover plates up to 1.2x larger. Fewer levels
/// cost less and leave more of the frame's keypoints at the finer levels, where the plates
/// of the real sequences are.
constexpr int kFrameLevels = 2;
constexpr int kReferenceLevels = 8;
/// ORB's FAST corner threshold: 12 on the artwork (the printed picture is low-contrast in its
/// bright parts; more candidates let the Harris ranking pick the best spread, once), 20 in
/// the frame (OpenCV's default: as many correct matches on the real frames, 15 % faster).
/// The retry is for hard views, where a dark or hazy plate has little contrast: 12 again.
constexpr int kReferenceFastThreshold = 12;
constexpr int kFrameFastThreshold = 20;
constexpr int kRetryFastThreshold = 12;
/// Tilt factor of the retry's simulated views of the artwork: 2, 60 degrees. ORB matches the
/// artwork itself to about 50-55 degrees, so one tilt covers the rest of the range.
constexpr double kRetryTilt = 2.0;

/// `image` as 8-bit grey, in `buffer` unless it already is grey; empty for other types.
cv::Mat to_grey(const cv::Mat &image, cv::Mat &buffer)
{
  if (image.type() == CV_8UC1)
    return image;
  if (image.type() == CV_8UC3)
    cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
  else if (image.type() == CV_8UC4)
    cv::cvtColor(image, buffer, cv::COLOR_BGRA2GRAY);
  else
    return cv::Mat();
  return buffer;
}

double cross(const cv::Point2d &a, const cv::Point2d &b) { return a.x * b.y - a.y * b.x; }

/// Convex, clockwise in the image like the artwork itself (a mirrored view is impossible for
/// a plate seen from the front), no side shorter than `min_side`, no angle sharper than
/// `min_angle_deg` or flatter than 180 - min_angle_deg.
bool plausible_quadrilateral(const std::array<cv::Point2d, 5> &points, double min_side, double min_angle_deg)
{
  const double sin_min = std::sin(min_angle_deg * CV_PI / 180.0);
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = points[k], b = points[(k + 1) % 4], c = points[(k + 2) % 4];
    if (!std::isfinite(a.x) || !std::isfinite(a.y))
      return false;
    const cv::Point2d ab = b - a, bc = c - b;
    const double lab = std::hypot(ab.x, ab.y), lbc = std::hypot(bc.x, bc.y);
    if (lab < min_side || lbc < min_side)
      return false;
    // With y down, a clockwise turn has a positive cross product; sin of the exterior
    // angle equals sin of the interior one.
    if (cross(ab, bc) < sin_min * lab * lbc)
      return false;
  }
  return true;
}

/// The last pass's scale, for frames too blurred for keypoints at the finer ones.
constexpr double kBlurRetryScale = 0.3;
/// Coarser reference levels tried when the alignment fails (a blurred frame).
constexpr int kBlurRetryLevels = 2;

/// Fraction of the quadrilateral p1..p4 (the reference's corners) inside an image of `size`.
double plate_fraction_in_view(const std::array<cv::Point2d, 5> &points, const cv::Size &size)
{
  return share_in_image({points[0], points[1], points[2], points[3]}, size);
}

std::array<cv::Point2d, 5> mapped(const cv::Matx33d &h, const cv::Size &reference_size)
{
  const std::array<cv::Point2d, 5> artwork = texture_marker::artwork_points(reference_size);
  std::vector<cv::Point2d> image(artwork.begin(), artwork.end());
  cv::perspectiveTransform(image, image, h);
  std::array<cv::Point2d, 5> points;
  std::copy(image.begin(), image.end(), points.begin());
  return points;
}

}  // namespace

std::string default_texture_reference() { return "/usr/share/visp-images-data/ViSP-images/Klimt/Klimt.ppm"; }

cv::Mat read_texture_reference(const std::string &path) { return read_image_file(path, "texture reference"); }

TextureMarkerDetector::TextureMarkerDetector(const cv::Mat &reference, const TextureMarkerParams &params)
    : params_(params)
{
  validate(params_);
  cv::Mat reference_buffer;
  const cv::Mat grey = to_grey(reference, reference_buffer).clone();
  if (grey.empty() || grey.cols < 32 || grey.rows < 32)
    throw std::invalid_argument("texture reference must be an 8-bit image of at least 32 x 32 pixels");
  reference_size_ = grey.size();
  references_ = artwork_keypoints(grey, params_.retry_scale > 0.0 ? params_.retry_tilt_directions : 0);
  if (references_.front().keypoints.size() < kMinReferenceKeypoints)
    throw std::invalid_argument("texture reference has only " + std::to_string(references_.front().keypoints.size()) +
                                " " + params_.features + " keypoints; it needs at least " +
                                std::to_string(kMinReferenceKeypoints) + " (a picture with more texture)");
  extractor_ = make_feature_extractor(params_.features, params_.frame_keypoints, kFrameLevels, kFrameFastThreshold);
  retry_extractor_ =
      make_feature_extractor(params_.features, params_.retry_keypoints, kFrameLevels, kRetryFastThreshold);
  plate_reference_ = make_plate_reference(grey);
}

std::vector<KeypointSet> TextureMarkerDetector::artwork_keypoints(const cv::Mat &grey, int tilt_directions) const
{
  // Resampled to reference_side_px first: the scales at which plates are found then do not
  // depend on the artwork file's resolution (Klimt is 558 px wide, Marker3 250 px).
  const double scale = params_.reference_side_px / static_cast<double>(std::max(grey.cols, grey.rows));
  cv::Mat resampled;
  cv::resize(grey, resampled, cv::Size(), scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const cv::Ptr<cv::Feature2D> extractor =
      make_feature_extractor(params_.features, params_.reference_keypoints, kReferenceLevels, kReferenceFastThreshold);
  std::vector<KeypointSet> sets{extract_keypoints(*extractor, resampled, params_.reference_keypoints)};
  for (KeypointSet &view : tilted_view_keypoints(resampled, kRetryTilt, tilt_directions, *extractor,
                                                 params_.reference_keypoints))
    sets.push_back(std::move(view));
  const cv::Matx33d to_artwork = resize_scaling(scale).inv();
  for (KeypointSet &set : sets)
    for (cv::KeyPoint &k : set.keypoints) {
      const cv::Vec3d p = to_artwork * cv::Vec3d(k.pt.x, k.pt.y, 1.0);
      k.pt = cv::Point2f(static_cast<float>(p[0]), static_cast<float>(p[1]));
    }
  return sets;
}

KeypointSet TextureMarkerDetector::frame_keypoints(const cv::Mat &grey, double scale, cv::Feature2D &extractor,
                                                   int max_keypoints)
{
  cv::Mat search = grey;
  if (scale < 1.0) {
    cv::resize(grey, search_buffer_, cv::Size(), scale, scale, cv::INTER_AREA);
    search = search_buffer_;
  }
  return extract_keypoints(extractor, search, max_keypoints);
}

std::optional<cv::Matx33d> TextureMarkerDetector::keypoint_homography(const KeypointSet &frame, double scale,
                                                                      const KeypointSet &reference) const
{
  const std::vector<cv::DMatch> matches = ratio_test_matches(frame.descriptors, reference.descriptors, params_.ratio);
  if (matches.size() < static_cast<std::size_t>(params_.min_inliers))
    return std::nullopt;
  std::vector<cv::Point2f> from, to;
  for (const cv::DMatch &m : matches) {
    from.push_back(reference.keypoints[static_cast<std::size_t>(m.trainIdx)].pt);
    to.push_back(frame.keypoints[static_cast<std::size_t>(m.queryIdx)].pt);
  }
  cv::Mat inlier_mask;
  const cv::Mat h = cv::findHomography(from, to, cv::RANSAC, params_.ransac_threshold_px * scale, inlier_mask, 2000, 0.995);
  if (h.empty())
    return std::nullopt;
  const int inliers = cv::countNonZero(inlier_mask);
  if (inliers < params_.min_inliers || inliers < params_.min_inlier_ratio * static_cast<double>(matches.size()))
    return std::nullopt;
  return cv::Matx33d(resize_scaling(scale).inv() * cv::Matx33d(h));
}

TextureMarkerDetector::Attempt TextureMarkerDetector::verified(const cv::Mat &grey,
                                                               const PlateAlignment &alignment) const
{
  if (alignment.correlation < params_.min_correlation)
    return {MarkerDetection::not_found(not_found_reason::kAppearance), false};
  const std::array<cv::Point2d, 5> points = mapped(alignment.artwork_to_image, reference_size_);
  if (!plausible_quadrilateral(points, params_.min_side_px, params_.min_angle_deg))
    return {MarkerDetection::not_found(not_found_reason::kModelResidual), false};
  if (plate_fraction_in_view(points, grey.size()) < kMinPlateShareInView)
    return {MarkerDetection::not_found(not_found_reason::kOutOfView), true};
  return {found_detection({points[0], points[1], points[2], points[3]}, points[4], alignment.artwork_to_image,
                          grey.size()),
          false};
}

MarkerDetection TextureMarkerDetector::detect(const cv::Mat &image)
{
  const cv::Mat grey = to_grey(image, grey_buffer_);
  if (grey.empty())
    return MarkerDetection::not_found(not_found_reason::kImageType);
  // The most telling reason of the attempts: a candidate that failed a check beats none.
  const char *reason = not_found_reason::kNoCandidate;
  std::vector<double> scales{params_.detection_scale};
  if (params_.retry_scale > 0.0) {
    scales.push_back(params_.retry_scale);
    // A blurred frame has its corners back at a coarse scale, where the blur is a pixel or two.
    scales.push_back(kBlurRetryScale);
  }
  for (std::size_t pass = 0; pass < scales.size(); ++pass) {
    const double scale = scales[pass];
    if (std::min(grey.cols, grey.rows) * scale < params_.min_side_px)
      continue;  // no room for a marker of the smallest accepted size
    const bool retry = pass > 0;
    const KeypointSet frame = frame_keypoints(grey, scale, retry ? *retry_extractor_ : *extractor_,
                                              retry ? params_.retry_keypoints : params_.frame_keypoints);
    // The first pass matches the artwork only; the retry the tilted views too, in turn.
    const std::size_t references = retry ? references_.size() : 1;
    for (std::size_t r = 0; r < references; ++r) {
      const Attempt attempt = aligned_and_verified(grey, frame, scale, references_[r]);
      if (attempt.detection.found || attempt.partly_outside)
        return attempt.detection;
      if (attempt.detection.reason == not_found_reason::kAppearance)
        reason = not_found_reason::kAppearance;
      else if (attempt.detection.reason == not_found_reason::kModelResidual && reason != not_found_reason::kAppearance)
        reason = not_found_reason::kModelResidual;
    }
  }
  return MarkerDetection::not_found(reason);
}

TextureMarkerDetector::Attempt TextureMarkerDetector::aligned_and_verified(const cv::Mat &grey,
                                                                           const KeypointSet &frame, double scale,
                                                                           const KeypointSet &reference)
{
  const std::optional<cv::Matx33d> initial = keypoint_homography(frame, scale, reference);
  if (!initial)
    return {};
  const Attempt off_model{MarkerDetection::not_found(not_found_reason::kModelResidual), false};
  const std::array<cv::Point2d, 5> before = mapped(*initial, reference_size_);
  if (!plausible_quadrilateral(before, params_.min_side_px, params_.min_angle_deg))
    return off_model;
  // A blurred frame loses the fine reference's texture: the alignment is tried once more on
  // the coarser levels, for that case only; the blur pass starts there.
  std::optional<PlateAlignment> alignment;
  for (int coarser = scale < kBlurRetryScale + 1e-9 ? 1 : 0; coarser <= kBlurRetryLevels && !alignment; ++coarser)
    alignment = align_plate(grey, plate_reference_, *initial,
                            AlignmentSettings{params_.detect_klt_levels, params_.min_tracked_fraction, coarser}, workspace_);
  if (!alignment)
    return off_model;
  const std::array<cv::Point2d, 5> after = mapped(alignment->artwork_to_image, reference_size_);
  double shift = 0.0;
  for (int k = 0; k < 5; ++k)
    shift = std::max(shift, cv::norm(after[k] - before[k]));
  // Keypoints found on a coarser pass than the first place the plate less precisely.
  if (shift > params_.max_refinement_shift_px * std::max(1.0, params_.detection_scale / scale))
    return off_model;
  return verified(grey, *alignment);
}

MarkerDetection TextureMarkerDetector::track(const cv::Mat &image, const MarkerDetection &previous)
{
  if (previous.found && previous.artwork_to_image) {
    const cv::Mat grey = to_grey(image, grey_buffer_);
    if (grey.empty())
      return MarkerDetection::not_found(not_found_reason::kImageType);
    const AlignmentSettings settings{params_.track_klt_levels, params_.min_tracked_fraction, 0};
    if (const std::optional<PlateAlignment> alignment =
            align_plate(grey, plate_reference_, *previous.artwork_to_image, settings, workspace_)) {
      const Attempt attempt = verified(grey, *alignment);
      if (attempt.detection.found || attempt.partly_outside)
        return attempt.detection;
    }
  }
  return detect(image);
}

}  // namespace vservo
