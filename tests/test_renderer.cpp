// The renderer puts the marker where the exact projection says. Checked against
// render-independent truth: the exact centroid of each projected disc (integrated through
// the homography), AprilTag corners found by ViSP's detector, and the colour detector.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <visp3/robot/vpImageSimulator.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

vpHomogeneousMatrix start_camera() { return world_T_camera(make_pa10_model(), pa10_start_configuration()); }

// Marker poses seen from the start camera: the start pose, then tilted, rotated and shifted
// versions of it (in the marker's own frame).
std::vector<vpHomogeneousMatrix> test_marker_poses()
{
  const vpHomogeneousMatrix start = marker_start_pose();
  return {start,
          start * pose_from_xyz_rpy({0.0, 0.0, 0.0, deg_to_rad(30), 0.0, 0.0}),
          start * pose_from_xyz_rpy({0.05, -0.03, 0.0, deg_to_rad(-20), deg_to_rad(35), deg_to_rad(10)}),
          start * pose_from_xyz_rpy({0.0, -0.06, 0.05, deg_to_rad(60), deg_to_rad(-20), deg_to_rad(25)})};
}

// Every test pose shows the whole plate, so every reference point is visible.
void expect_plate_in_view(const cv::Matx33d &H, const cv::Size &artwork)
{
  for (const cv::Point2d corner : {cv::Point2d(-0.5, -0.5), cv::Point2d(artwork.width - 0.5, -0.5),
                                   cv::Point2d(artwork.width - 0.5, artwork.height - 0.5),
                                   cv::Point2d(-0.5, artwork.height - 0.5)}) {
    const cv::Vec3d q = H * cv::Vec3d(corner.x, corner.y, 1.0);
    ASSERT_TRUE(inside_image(course_camera().image_size, q[0] / q[2], q[1] / q[2])) << "test pose leaves the view: plate corner at " << q[0] / q[2] << ", " << q[1] / q[2];
  }
}

// Image radius of a disc of radius r artwork pixels at artwork point c (upper bound).
double projected_radius(const cv::Matx33d &H, const cv::Point2d &c, double r)
{
  double radius = 0;
  const cv::Vec3d centre = H * cv::Vec3d(c.x, c.y, 1.0);
  for (int k = 0; k < 16; ++k) {
    const double phi = k * CV_PI / 8;
    const cv::Vec3d q = H * cv::Vec3d(c.x + r * std::cos(phi), c.y + r * std::sin(phi), 1.0);
    radius = std::max(radius, std::hypot(q[0] / q[2] - centre[0] / centre[2], q[1] / q[2] - centre[1] / centre[2]));
  }
  return radius;
}

cv::Point2d apply(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// The exact image-area centroid of the disc (centre c, radius r, artwork pixels) mapped by
// H: integral of H(p) |det dH/dp| over the disc, by the midpoint rule on a fine polar grid.
cv::Point2d projected_disc_centroid(const cv::Matx33d &H, const cv::Point2d &c, double r)
{
  constexpr int radial = 200, angular = 720;
  cv::Point2d sum(0, 0);
  double area = 0;
  for (int i = 0; i < radial; ++i) {
    const double rho = (i + 0.5) * r / radial;
    for (int k = 0; k < angular; ++k) {
      const double phi = (k + 0.5) * 2 * CV_PI / angular;
      const cv::Point2d p(c.x + rho * std::cos(phi), c.y + rho * std::sin(phi));
      const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
      // |det| of the homography's Jacobian at p: det(H) / w^3.
      const double weight = std::abs(cv::determinant(H)) / std::pow(q[2], 3) * rho;
      sum += weight * cv::Point2d(q[0] / q[2], q[1] / q[2]);
      area += weight;
    }
  }
  return sum / area;
}

// Coverage-weighted centroid of the pixels of one disc colour, near `seed`.
cv::Point2d rendered_disc_centroid(const cv::Mat &bgr, bool red, const cv::Point2d &seed, double search_radius)
{
  cv::Point2d sum(0, 0);
  double total = 0;
  for (int y = std::max(0, int(seed.y - search_radius)); y < std::min(bgr.rows, int(seed.y + search_radius)); ++y) {
    for (int x = std::max(0, int(seed.x - search_radius)); x < std::min(bgr.cols, int(seed.x + search_radius));
         ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      // The plate is pure green, discs pure red/blue: a plate/disc pixel is a mix of the two
      // (disc + green = 255, third channel 0) whose disc channel is the coverage. Anything
      // else is background.
      const int disc = red ? p[2] : p[0], other = red ? p[0] : p[2];
      if (other > 20 || std::abs(disc + p[1] - 255) > 20)
        continue;
      const double coverage = disc / 255.0;
      sum += coverage * cv::Point2d(x, y);
      total += coverage;
    }
  }
  return total > 0 ? sum / total : cv::Point2d(-1, -1);
}

TEST(PlateGeometry, HomographyAgreesWithPointProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, plate);
    for (const cv::Point2d &a : artwork.reference_points) {
      cv::Point2d projected;
      ASSERT_TRUE(project_plate_point(course_camera().parameters, camera_T_world * marker, plate_point(plate, a), projected));
      const cv::Point2d through_h = apply(H, a);
      EXPECT_NEAR(projected.x, through_h.x, 1e-9);
      EXPECT_NEAR(projected.y, through_h.y, 1e-9);
    }
  }
}

TEST(PlateGeometry, ArtworkCentreIsMarkerOrigin)
{
  // Artwork (124.5, 124.5) is the middle of a 250 px artwork whose pixels span -0.5..249.5.
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  const vpColVector centre = plate_point(plate, {124.5, 124.5});
  EXPECT_NEAR(centre[0], 0.0, 1e-15);
  EXPECT_NEAR(centre[1], 0.0, 1e-15);
  const vpColVector corner = plate_point(plate, {-0.5, -0.5});
  // The picture's top-left corner is at (-x, +y): see Plate.
  EXPECT_NEAR(corner[0], -0.125, 1e-15);
  EXPECT_NEAR(corner[1], 0.125, 1e-15);
  // At q0 the marker origin projects to (563.86, 458.06) (issue 2 check value).
  cv::Point2d origin;
  ASSERT_TRUE(project_plate_point(course_camera().parameters, start_camera().inverse() * marker_start_pose(), centre, origin));
  EXPECT_NEAR(origin.x, 563.86, 0.01);
  EXPECT_NEAR(origin.y, 458.06, 0.01);
}

TEST(MarkerTextures, ColorDiscsHaveTheirAreaAndCentre)
{
  const vpImage<vpRGBa> art = draw_color_marker();
  ASSERT_EQ(art.getWidth(), 250u);
  ASSERT_EQ(art.getHeight(), 250u);
  cv::Point2d sum(0, 0);
  double area = 0;
  for (unsigned i = 0; i < 125; ++i)
    for (unsigned j = 0; j < 125; ++j) {
      const double coverage = art[i][j].R / 255.0;  // only the red disc is in this quadrant
      sum += coverage * cv::Point2d(j, i);
      area += coverage;
    }
  const double r = color_marker::kDiscRadius;
  EXPECT_NEAR(area, CV_PI * r * r, 0.002 * CV_PI * r * r);
  EXPECT_NEAR(sum.x / area, color_marker::kArtworkPoints[0].x, 0.01);
  EXPECT_NEAR(sum.y / area, color_marker::kArtworkPoints[0].y, 0.01);
  EXPECT_EQ(art[177][175].B, 255);
  EXPECT_EQ(art[5][5].G, 255);
}

// Where row `row` of the artwork, interpolated linearly between pixels as the renderer's
// bilinear lookup does, crosses half-way between white and black, in columns from..to: where
// the line detectors put the edges.
std::vector<double> half_level_crossings(const vpImage<vpRGBa> &art, unsigned row, int from, int to)
{
  std::vector<double> crossings;
  for (int j = from; j < to; ++j) {
    const double a = art[row][j].G - 127.5, b = art[row][j + 1].G - 127.5;
    if (a * b < 0)
      crossings.push_back(j + a / (a - b));
  }
  return crossings;
}

TEST(MarkerTextures, LineMarkersHaveTheirLinesWhereTheGroundTruthSays)
{
  const vpImage<vpRGBa> thin = draw_thinline_marker();
  // Row 124 crosses the three vertical lines, 2 px wide.
  for (const double x : {36.503, 71.72, 212.497}) {
    const std::vector<double> edges = half_level_crossings(thin, 124, int(x) - 4, int(x) + 4);
    ASSERT_EQ(edges.size(), 2u) << "line x = " << x;
    EXPECT_NEAR((edges[0] + edges[1]) / 2, x, 0.01) << "line x = " << x;
    EXPECT_NEAR(edges[1] - edges[0], 2.0, 0.01) << "line x = " << x;
  }
  const std::vector<double> bar = half_level_crossings(draw_thickline_marker(), 124, 25, 80);
  ASSERT_EQ(bar.size(), 2u);
  EXPECT_NEAR(bar[0], 34.26, 0.01);
  EXPECT_NEAR(bar[1], 69.72, 0.01);
}

TEST(SceneRenderer, BackgroundFillsTheStartView)
{
  SceneRenderer renderer(course_camera(), draw_color_marker(), draw_default_background());
  const cv::Mat view = renderer.render_bgr(start_camera(), marker_start_pose());
  ASSERT_EQ(view.cols, course_camera().image_size.width);
  ASSERT_EQ(view.rows, course_camera().image_size.height);
  cv::Mat grey;
  cv::cvtColor(view, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey == 0), 0) << "pixels not covered by the background plane";
}

// The marker's pixels as vpImageSimulator's bilinear lookup on the artwork itself draws them
// (alpha 0 where it draws nothing), in the view's size.
cv::Mat bilinear_marker_rgba(const MarkerArtwork &artwork, const vpHomogeneousMatrix &camera_T_marker)
{
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  std::array<vpColVector, 4> corners = simulator_corners(plate);
  vpImageSimulator simulator(vpImageSimulator::COLORED);
  simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  simulator.init(artwork.image, corners.data());
  simulator.setCameraPosition(camera_T_marker);
  vpImage<vpRGBa> canvas(course_camera().image_size.height + 1, course_camera().image_size.width + 1, vpRGBa(0, 0, 0, 0));
  simulator.getImage(canvas, course_camera().parameters);
  const cv::Mat rgba(course_camera().image_size.height + 1, course_camera().image_size.width + 1, CV_8UC4, canvas.bitmap);
  return rgba(cv::Rect(0, 0, course_camera().image_size.width, course_camera().image_size.height)).clone();
}

// The renderer's shortcuts (background skipped under the marker, the marker's nearest-texel
// lookup on a finer artwork) change no background pixel, and marker pixels only at sharp
// edges, by a fraction of a full step (the sampling position is off by up to half a pre-sampled
// texel, 1/32 artwork pixel).
TEST(SceneRenderer, ViewIsTheBackgroundWithTheBilinearMarkerOnIt)
{
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  const vpHomogeneousMatrix out_of_sight = marker_start_pose() * pose_from_xyz_rpy({5.0, 0, 0, 0, 0, 0});
  for (const MarkerKind kind : {MarkerKind::color, MarkerKind::thinline}) {
    const MarkerArtwork artwork = make_marker_artwork(kind);
    SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
    const cv::Mat background = renderer.render_bgr(start_camera(), out_of_sight);
    for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
      const cv::Mat view = renderer.render_bgr(start_camera(), marker);
      const cv::Mat reference_rgba = bilinear_marker_rgba(artwork, camera_T_world * marker);
      cv::Mat alpha, reference;
      cv::extractChannel(reference_rgba, alpha, 3);
      const cv::Mat on_marker = alpha != 0;
      cv::cvtColor(reference_rgba, reference, cv::COLOR_RGBA2BGR);
      reference.setTo(0, ~on_marker);
      cv::Mat expected = background.clone();
      expected.setTo(0, on_marker);
      expected += reference;
      cv::Mat difference;
      cv::absdiff(view, expected, difference);
      cv::Mat off_marker_difference = difference.clone();
      off_marker_difference.setTo(0, on_marker);
      EXPECT_EQ(cv::norm(off_marker_difference, cv::NORM_INF), 0.0) << marker_kind_name(kind) << ": background changed";
      EXPECT_LE(cv::norm(difference, cv::NORM_INF), 32.0) << marker_kind_name(kind);
      EXPECT_LT(cv::mean(difference, on_marker)[0], 0.5) << marker_kind_name(kind) << ": mean over the marker";
    }
  }
}

// vpImageSimulator draws nothing of a plate seen from behind: the view is the background.
TEST(SceneRenderer, MarkerTurnedAwayLeavesTheBackground)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const cv::Mat background =
      renderer.render_bgr(start_camera(), marker_start_pose() * pose_from_xyz_rpy({5.0, 0, 0, 0, 0, 0}));
  const cv::Mat turned_away =
      renderer.render_bgr(start_camera(), marker_start_pose() * pose_from_xyz_rpy({0, 0, 0, 0, deg_to_rad(180), 0}));
  EXPECT_EQ(cv::norm(turned_away, background, cv::NORM_INF), 0.0);
}

TEST(SceneRenderer, DiscCentroidsMatchTheExactProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const cv::Mat view = renderer.render_bgr(start_camera(), marker);
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    expect_plate_in_view(H, renderer.marker_plate().artwork_size);
    for (std::size_t k = 0; k < artwork.reference_points.size(); ++k) {
      const cv::Point2d &centre = artwork.reference_points[k];
      const cv::Point2d truth = projected_disc_centroid(H, centre, color_marker::kDiscRadius);
      // Discs are 105 artwork px apart: a window 1.2 radii wide holds one disc only.
      const cv::Point2d seen =
          rendered_disc_centroid(view, k == 0, apply(H, centre), 1.2 * projected_radius(H, centre, color_marker::kDiscRadius));
      EXPECT_LT(cv::norm(seen - truth), 0.1) << "disc " << k + 1 << " seen at " << seen << ", exact " << truth;
    }
  }
}

TEST(SceneRenderer, AprilTagCornersFoundWhereTheExactProjectionSays)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::apriltag);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  detector.setAprilTagQuadDecimate(1);
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    vpImage<vpRGBa> view;
    renderer.render(start_camera(), marker, view);
    vpImage<unsigned char> grey;
    vpImageConvert::convert(view, grey);
    ASSERT_TRUE(detector.detect(grey));
    ASSERT_EQ(detector.getNbObjects(), 1u);
    const std::vector<vpImagePoint> corners = detector.getPolygon(0);
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    expect_plate_in_view(H, renderer.marker_plate().artwork_size);
    for (const cv::Point2d &a : artwork.reference_points) {
      const cv::Point2d exact = apply(H, a);
      cv::Point2d nearest(1e9, 1e9);
      for (const vpImagePoint &c : corners) {
        // The AprilTag library puts pixel centres at +0.5 (the top-left pixel spans 0..1);
        // the project's convention has them at integers.
        const cv::Point2d offset = cv::Point2d(c.get_u() - 0.5, c.get_v() - 0.5) - exact;
        if (cv::norm(offset) < cv::norm(nearest))
          nearest = offset;
      }
      EXPECT_LT(cv::norm(nearest), 0.5) << "tag corner at artwork " << a << " off by " << nearest;
    }
  }
}

TEST(SceneRenderer, ColorDetectorFindsRenderedDiscsAtTheExactProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("color");
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const MarkerDetection found = detector->detect(renderer.render_bgr(start_camera(), marker));
    ASSERT_TRUE(found.found);
    ASSERT_EQ(found.points.size(), artwork.reference_points.size());
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, renderer.marker_plate());
    for (std::size_t k = 0; k < artwork.reference_points.size(); ++k) {
      const cv::Point2d exact = apply(H, artwork.reference_points[k]);
      const cv::Point2d seen(found.points[k].get_u(), found.points[k].get_v());
      EXPECT_LT(cv::norm(seen - exact), 0.5) << "p" << k + 1 << " detected at " << seen << ", exact " << exact;
    }
  }
}

TEST(ImageDegradation, GainBlurAndNoiseChangeTheImageRepeatably)
{
  cv::Mat flat(64, 64, CV_8UC3, cv::Scalar(100, 100, 100));
  ImageDegradation degradation;
  degradation.illumination_gain = 1.5;
  cv::Mat brighter = flat.clone();
  degrade_image(brighter, degradation, 0);
  EXPECT_EQ(brighter.at<cv::Vec3b>(10, 10), cv::Vec3b(150, 150, 150));
  degradation = {};
  degradation.noise_sigma = 10;
  cv::Mat a = flat.clone(), b = flat.clone(), c = flat.clone();
  degrade_image(a, degradation, 3);
  degrade_image(b, degradation, 3);
  degrade_image(c, degradation, 4);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  cv::Scalar mean, deviation;
  cv::meanStdDev(a, mean, deviation);
  EXPECT_NEAR(deviation[0], 10.0, 1.0);
  degradation.noise_sigma = -1;
  EXPECT_THROW(degrade_image(a, degradation, 0), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
