// Every marker is defined once (src/features): the artwork the project draws from that
// definition, rendered and detected, gives back the defined reference points. Each detected
// point must be the defined one projected through the plate pose and the camera, by an exact
// pinhole projection computed here, to 0.05 px.

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

constexpr double kDistanceM = 0.5;
constexpr double kPlateSideM = 0.25;

// The AprilTag detector refines the tag's edges (the apriltag library's refine_edges, as ViSP
// 3.5 bundles it) from grey levels read at whole pixels. On a plate square to the image axes
// every sample along an edge has the same sub-pixel phase, so that error does not average
// out: its corners are held to what the library achieves there, the other markers to 0.05 px.
double tolerance_px(MarkerKind kind) { return kind == MarkerKind::apriltag ? 0.4 : 0.05; }

// The plate 0.5 m straight ahead, fronto-parallel and upright: turned by 180 degrees about the
// camera's x axis, so its frame's +y (the picture's top) points up the image and its +z at the
// camera.
vpHomogeneousMatrix camera_T_plate()
{
  return vpHomogeneousMatrix(vpTranslationVector(0, 0, kDistanceM), vpThetaUVector(M_PI, 0, 0));
}

// Artwork point -> image pixel, written out: the W x H artwork's pixels cover the 0.25 m
// plate, (-0.5, -0.5) its top-left corner at (-0.125, +0.125) m; camera_T_plate() maps the
// plate point (x, y, 0) to (x, -y, 0.5) in the camera; then the pinhole.
cv::Point2d exact_pixel(const vpCameraParameters &camera, const cv::Size &artwork, const cv::Point2d &a)
{
  const double x = (a.x + 0.5) / artwork.width * kPlateSideM - kPlateSideM / 2;
  const double y = kPlateSideM / 2 - (a.y + 0.5) / artwork.height * kPlateSideM;
  return {camera.get_u0() + camera.get_px() * x / kDistanceM, camera.get_v0() + camera.get_py() * -y / kDistanceM};
}

std::string offset(const cv::Point2d &seen, const cv::Point2d &exact)
{
  std::ostringstream s;
  s << "detected at " << seen << ", exact " << exact << ", off by " << seen - exact;
  return s.str();
}

TEST(MarkerGeometry, EveryMarkerIsDetectedWhereItsDefinitionSays)
{
  const CameraModel camera = course_camera();
  const vpHomogeneousMatrix world_T_marker = marker_start_pose();
  const vpHomogeneousMatrix world_T_camera = world_T_marker * camera_T_plate().inverse();
  for (const std::string &name : marker_kind_names()) {
    const MarkerKind kind = parse_marker_kind(name);
    const MarkerArtwork artwork = make_marker_artwork(kind);
    const cv::Size size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()));
    SceneRenderer renderer(camera, artwork.image, draw_default_background());
    const MarkerDetection found = make_detector(name)->detect(renderer.render_bgr(world_T_camera, world_T_marker));
    ASSERT_TRUE(found.found) << name;
    ASSERT_EQ(found.points.size(), artwork.reference_points.size()) << name;
    for (std::size_t k = 0; k < found.points.size(); ++k) {
      const cv::Point2d seen(found.points[k].get_u(), found.points[k].get_v());
      const cv::Point2d exact = exact_pixel(camera.parameters, size, artwork.reference_points[k]);
      EXPECT_LT(cv::norm(seen - exact), tolerance_px(kind)) << name << " p" << k + 1 << " " << offset(seen, exact);
    }
    const cv::Point2d centre(found.center.get_u(), found.center.get_v());
    const cv::Point2d exact_centre = exact_pixel(camera.parameters, size, artwork.center);
    EXPECT_LT(cv::norm(centre - exact_centre), tolerance_px(kind)) << name << " c " << offset(centre, exact_centre);
  }
}

}  // namespace
}  // namespace vservo
