// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/SceneRenderer.h>

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

#include <vservo/camera/CameraProjection.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

// vpImageSimulator's bilinear lookup (in double, three libm round() a pixel) is half of the
// marker's render time. Its nearest-texel lookup on the artwork pre-sampled 16x finer, once,
// gives the bilinear image to within 1/32 artwork pixel in sampling position at half the cost.
// On a plate square to the image axes every pixel along a line reads the artwork at the same
// offset, so nothing averages it out: at 16x the edges of the line markers seen face-on at
// 0.5 m stay within 0.02 px (MarkerGeometry test); at 8x they would be up to 0.07 px off.
constexpr unsigned kPresampleFactor = 16;
// Beyond this side the fine texture would pass 64 MB (the 558 x 560 Klimt): such artworks
// keep the bilinear lookup.
constexpr unsigned kMaxPresampledSidePx = 4096;

// Alpha 0 is what marks a pixel nothing painted: the artworks' own pixels are opaque.
void make_opaque(cv::Mat &rgba)
{
  const int alpha_channel[] = {0, 3};
  const cv::Mat opaque(rgba.size(), CV_8UC1, cv::Scalar(vpRGBa::alpha_default));
  cv::mixChannels(&opaque, 1, &rgba, 1, alpha_channel, 1);
}

// Pre-sampled texel k holds the artwork's bilinear value at (k + 0.5)(n - 1)/(n' - 1): for a
// plate coordinate v in (0, 1) the nearest-texel lookup reads texel floor(v (n' - 1)), the
// bilinear one the artwork at v (n - 1).
vpImage<vpRGBa> presampled(const vpImage<vpRGBa> &artwork, unsigned factor)
{
  const unsigned width = artwork.getWidth(), height = artwork.getHeight();
  vpImage<vpRGBa> fine(height * factor, width * factor);
  const cv::Mat source(static_cast<int>(height), static_cast<int>(width), CV_8UC4, const_cast<vpRGBa *>(artwork.bitmap));
  cv::Mat target(static_cast<int>(fine.getHeight()), static_cast<int>(fine.getWidth()), CV_8UC4, fine.bitmap);
  const double sx = (width - 1.0) / (fine.getWidth() - 1.0), sy = (height - 1.0) / (fine.getHeight() - 1.0);
  const cv::Matx23d fine_to_artwork(sx, 0, 0.5 * sx, 0, sy, 0.5 * sy);
  cv::warpAffine(source, target, fine_to_artwork, target.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  // Opaque, as the bilinear lookup's pixels are: fill_undrawn() tells drawn pixels by it.
  make_opaque(target);
  return fine;
}

void init_simulator(vpImageSimulator &simulator, const vpImage<vpRGBa> &artwork, const Plate &plate)
{
  std::array<vpColVector, 4> corners = simulator_corners(plate);
  if (std::max(artwork.getWidth(), artwork.getHeight()) * kPresampleFactor <= kMaxPresampledSidePx) {
    simulator.setInterpolationType(vpImageSimulator::SIMPLE);
    simulator.init(presampled(artwork, kPresampleFactor), corners.data());
  } else {
    simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    simulator.init(artwork, corners.data());
  }
}

// Distance (px) the rectangle keeps inside the marker's outline: vpImageSimulator draws the
// pixels whose centre lies inside it.
constexpr double kCoverMarginPx = 2.0;

// An axis-aligned rectangle of the view the marker is expected to cover, where the background
// need not be drawn (empty when the marker is not wholly in front of the camera). Only a
// guess, from the outline: fill_undrawn() completes what the marker did not draw.
cv::Rect expected_marker_cover(const CameraModel &camera, const vpHomogeneousMatrix &camera_T_marker,
                               const Plate &plate)
{
  std::vector<cv::Point2f> outline;
  for (const vpColVector &corner : simulator_corners(plate)) {
    cv::Point2d pixel;
    if (!project_plate_point(camera.parameters, camera_T_marker, corner, pixel))
      return {};
    outline.emplace_back(static_cast<float>(pixel.x), static_cast<float>(pixel.y));
  }
  const cv::Rect box = cv::boundingRect(outline);
  const cv::Point2f centre(box.x + box.width / 2.0f, box.y + box.height / 2.0f);
  // The bounding box shrunk about its centre until its corners are inside the outline
  // (for a convex outline the whole rectangle then is).
  for (float scale = 1.0f; scale > 0.05f; scale -= 0.05f) {
    const cv::Point2f half(scale * box.width / 2.0f, scale * box.height / 2.0f);
    const std::vector<cv::Point2f> corners = {centre - half, centre + cv::Point2f(half.x, -half.y), centre + half,
                                              centre + cv::Point2f(-half.x, half.y)};
    if (std::all_of(corners.begin(), corners.end(), [&](const cv::Point2f &c) {
          return cv::pointPolygonTest(outline, c, true) >= kCoverMarginPx;
        })) {
      const cv::Rect inner(cv::Point(cvCeil(centre.x - half.x), cvCeil(centre.y - half.y)),
                           cv::Point(cvFloor(centre.x + half.x) + 1, cvFloor(centre.y + half.y) + 1));
      return inner & cv::Rect(cv::Point(0, 0), camera.image_size);
    }
  }
  return {};
}

// The background plane is unbounded: its texture repeats, mirrored at its edges, so no tile
// boundary is a step in brightness (no straight edge a detector could take for a marker's),
// and only the plane's horizon limits what it covers. A pixel's ray d = K^-1 (u, v, 1) meets
// the plane {x : n.x = n.t} at s = n.t / n.d, in front of the camera when s > 0: where
// side . (u, v, 1) > 0 with the vector returned here.
cv::Vec3d background_side(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plane)
{
  const double nx = camera_T_plane[0][2], ny = camera_T_plane[1][2], nz = camera_T_plane[2][2];
  const double n_dot_t = nx * camera_T_plane[0][3] + ny * camera_T_plane[1][3] + nz * camera_T_plane[2][3];
  const double a = nx / camera.get_px(), b = ny / camera.get_py();
  return n_dot_t * cv::Vec3d(a, b, nz - a * camera.get_u0() - b * camera.get_v0());
}

bool sees_background(const cv::Vec3d &side, int u, int v) { return side.dot(cv::Vec3d(u, v, 1.0)) > 0; }

// Past the horizon a ray meets nothing. It is given the plane's point where its mirror image
// in the plane (R = I - 2 n n^T, camera frame) meets it: the view continues as the wall's
// reflection in the horizon line, the same texture with no edge there, as the two rays agree
// on the horizon itself. The texture-to-image map of those pixels is K R K^-1 H.
cv::Matx33d mirrored_past_horizon(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plane,
                                  const cv::Matx33d &artwork_to_canvas)
{
  const cv::Vec3d n(camera_T_plane[0][2], camera_T_plane[1][2], camera_T_plane[2][2]);
  const cv::Matx33d R = cv::Matx33d::eye() - 2.0 * n * n.t();
  const cv::Matx33d K = camera_matrix(camera);
  return K * R * K.inv() * artwork_to_canvas;
}

// The pixels that see the plane form a half-plane of the image: its corners decide for a rectangle.
bool background_fills(const cv::Vec3d &side, const cv::Rect &area)
{
  const int right = area.br().x - 1, bottom = area.br().y - 1;
  return sees_background(side, area.x, area.y) && sees_background(side, right, area.y) &&
         sees_background(side, right, bottom) && sees_background(side, area.x, bottom);
}

// 255 where a pixel of `area` looks past the plane's horizon (only called when the horizon is in view).
cv::Mat beyond_horizon(const cv::Vec3d &side, const cv::Rect &area)
{
  cv::Mat mask(area.size(), CV_8UC1);
  for (int y = 0; y < area.height; ++y)
    for (int x = 0; x < area.width; ++x)
      mask.at<uchar>(y, x) = sees_background(side, area.x + x, area.y + y) ? 0 : 255;
  return mask;
}

// The background through `artwork_to_canvas` into `target`, whose pixel (0, 0) is canvas
// pixel `origin`: the same pixels as in the whole canvas warped at once (the homography is
// only shifted).
void warp_background(const cv::Mat &background, const cv::Matx33d &artwork_to_canvas, const cv::Point &origin,
                     cv::Mat &target)
{
  if (target.empty())
    return;
  const cv::Matx33d shift(1, 0, -origin.x, 0, 1, -origin.y, 0, 0, 1);
  // cv::warpPerspective keeps source coordinates in 16 bits: parts of the plane more than
  // 32767 texels out (150 m for the default texture) show one texel, seen only near the horizon.
  cv::warpPerspective(background, target, shift * artwork_to_canvas, target.size(), cv::INTER_LINEAR,
                      cv::BORDER_REFLECT_101);
}

// The background everywhere in `canvas` but inside `hole`.
void warp_background_around(const cv::Mat &background, const cv::Matx33d &artwork_to_canvas, const cv::Rect &hole,
                            cv::Mat &canvas)
{
  const std::vector<cv::Rect> parts =
      hole.empty() ? std::vector<cv::Rect>{cv::Rect(0, 0, canvas.cols, canvas.rows)}
                   : std::vector<cv::Rect>{cv::Rect(0, 0, canvas.cols, hole.y),
                                           cv::Rect(0, hole.y, hole.x, hole.height),
                                           cv::Rect(hole.br().x, hole.y, canvas.cols - hole.br().x, hole.height),
                                           cv::Rect(0, hole.br().y, canvas.cols, canvas.rows - hole.br().y)};
  for (const cv::Rect &part : parts) {
    cv::Mat target = canvas(part);
    warp_background(background, artwork_to_canvas, part.tl(), target);
  }
}

// The background into the pixels of `hole` the marker left transparent: through
// `artwork_to_canvas`, or from `mirror_view` (the view past the horizon, over `hole`) for
// those marked in `past_horizon` (empty: none).
void fill_undrawn(const cv::Mat &background, const cv::Matx33d &artwork_to_canvas, const cv::Rect &hole,
                  const cv::Mat &past_horizon, const cv::Mat &mirror_view, cv::Mat &canvas)
{
  if (hole.empty())
    return;
  cv::Mat alpha;
  cv::extractChannel(canvas(hole), alpha, 3);
  const cv::Mat undrawn = alpha == 0;
  if (cv::countNonZero(undrawn) == 0)
    return;
  cv::Mat patch(hole.size(), CV_8UC4);
  warp_background(background, artwork_to_canvas, hole.tl(), patch);
  if (!past_horizon.empty())
    mirror_view.copyTo(patch, past_horizon);
  patch.copyTo(canvas(hole), undrawn);
}

int count_transparent(const cv::Mat &rgba)
{
  cv::Mat alpha;
  cv::extractChannel(rgba, alpha, 3);
  return cv::countNonZero(alpha == 0);
}

}  // namespace

SceneRenderer::SceneRenderer(const CameraModel &camera, const vpImage<vpRGBa> &marker_artwork,
                             const vpImage<vpRGBa> &background, const ImageDegradation &degradation)
    : camera_(camera),
      marker_plate_{cv::Size(static_cast<int>(marker_artwork.getWidth()), static_cast<int>(marker_artwork.getHeight())),
                    kMarkerPlateSizeM, kMarkerPlateSizeM},
      degradation_(degradation), marker_(vpImageSimulator::COLORED),
      background_plate_{cv::Size(static_cast<int>(background.getWidth()), static_cast<int>(background.getHeight())),
                        kBackgroundTileWidthM, kBackgroundTileHeightM}
{
  check_pinhole_camera(camera_, "scene renderer");
  init_simulator(marker_, marker_artwork, marker_plate_);
  background_rgba_ = cv::Mat(static_cast<int>(background.getHeight()), static_cast<int>(background.getWidth()), CV_8UC4,
                             const_cast<vpRGBa *>(background.bitmap))
                         .clone();
  make_opaque(background_rgba_);
}

void SceneRenderer::render_canvas(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker)
{
  // vpImageSimulator never fills the last row and column of its target (its region of
  // interest stops one short): render one larger and crop.
  canvas_.resize(static_cast<unsigned>(camera_.image_size.height) + 1,
                 static_cast<unsigned>(camera_.image_size.width) + 1);
  // The background is warped straight into the simulator's RGBA canvas (vpRGBa is 4 bytes,
  // R G B A): no conversion between the two passes.
  cv::Mat canvas_rgba(static_cast<int>(canvas_.getHeight()), static_cast<int>(canvas_.getWidth()), CV_8UC4,
                      reinterpret_cast<unsigned char *>(canvas_.bitmap));
  const vpHomogeneousMatrix camera_T_world = world_T_camera.inverse();
  const vpHomogeneousMatrix camera_T_marker = camera_T_world * world_T_marker;
  const vpHomogeneousMatrix camera_T_background = camera_T_world * background_pose();
  const cv::Matx33d background_to_canvas = artwork_to_image(camera_.parameters, camera_T_background, background_plate_);
  const cv::Vec3d side = background_side(camera_.parameters, camera_T_background);
  const cv::Rect whole(0, 0, canvas_rgba.cols, canvas_rgba.rows);
  const bool background_everywhere = background_fills(side, whole);
  // The marker is always in front of the background: drawn last, it needs no z-buffer, and
  // the background under it need not be drawn. Pixels there are marked transparent; any the
  // marker does not draw get the background afterwards.
  const cv::Rect cover = expected_marker_cover(camera_, camera_T_marker, marker_plate_);
  warp_background_around(background_rgba_, background_to_canvas, cover, canvas_rgba);
  // Past the horizon: which pixels, and the wall's mirror image there (warped once, for the
  // whole view; the marker's rectangle takes its part of both below).
  cv::Mat past_horizon, mirror_view;
  if (!background_everywhere) {
    past_horizon = beyond_horizon(side, whole);
    mirror_view.create(canvas_rgba.size(), CV_8UC4);
    warp_background(background_rgba_, mirrored_past_horizon(camera_.parameters, camera_T_background, background_to_canvas),
                    cv::Point(0, 0), mirror_view);
    mirror_view.copyTo(canvas_rgba, past_horizon);
  }
  canvas_rgba(cover).setTo(cv::Scalar::all(0));
  marker_.setCameraPosition(camera_T_marker);
  marker_.getImage(canvas_, camera_.parameters);
  fill_undrawn(background_rgba_, background_to_canvas, cover, past_horizon.empty() ? cv::Mat() : past_horizon(cover),
               mirror_view.empty() ? cv::Mat() : mirror_view(cover), canvas_rgba);
  // The warps write every pixel around `cover` (the plane or its mirror image past the
  // horizon), fill_undrawn() every one left in it; the count checks that.
  unpainted_pixels_ = background_everywhere ? 0 : count_transparent(view_rgba());
}

cv::Mat SceneRenderer::view_rgba() const
{
  const cv::Mat canvas_rgba(static_cast<int>(canvas_.getHeight()), static_cast<int>(canvas_.getWidth()), CV_8UC4,
                            const_cast<unsigned char *>(reinterpret_cast<const unsigned char *>(canvas_.bitmap)));
  return canvas_rgba(cv::Rect(cv::Point(0, 0), camera_.image_size));
}

void SceneRenderer::render(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker,
                           vpImage<vpRGBa> &image, std::uint64_t frame_index)
{
  cv::Mat bgr = render_bgr(world_T_camera, world_T_marker, frame_index);
  vpImageConvert::convert(bgr, image);
}

cv::Mat SceneRenderer::render_bgr(const vpHomogeneousMatrix &world_T_camera,
                                  const vpHomogeneousMatrix &world_T_marker, std::uint64_t frame_index)
{
  render_canvas(world_T_camera, world_T_marker);
  cv::Mat bgr;
  cv::cvtColor(view_rgba(), bgr, cv::COLOR_RGBA2BGR);
  degrade_image(bgr, degradation_, frame_index);
  return bgr;
}

}  // namespace vservo
