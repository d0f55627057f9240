// SPDX-License-Identifier: GPL-2.0-or-later
// camera/CameraProjection.h against the pinhole model written out here: the camera matrix, a
// camera-frame point's pixel and back, and pixel <-> normalised coordinates, with and without
// ViSP's radial distortion (u = u0 + px x (1 + kud r^2), x = (u - u0) (1 + kdu r'^2) / px).

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpCameraParameters.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/camera/CameraProjection.h>

namespace vservo {
namespace {

constexpr double kTolerance = 1e-12;

struct Pinhole {
  double px, py, u0, v0;
};

constexpr Pinhole kPinhole{812.5, 797.25, 501.75, 389.5};
constexpr double kKud = -0.21, kKdu = 0.23;

vpCameraParameters pinhole_camera() { return vpCameraParameters(kPinhole.px, kPinhole.py, kPinhole.u0, kPinhole.v0); }

vpCameraParameters distorted_camera()
{
  return vpCameraParameters(kPinhole.px, kPinhole.py, kPinhole.u0, kPinhole.v0, kKud, kKdu);
}

TEST(CameraProjection, CameraMatrixHoldsTheIntrinsics)
{
  for (const vpCameraParameters &camera : {pinhole_camera(), distorted_camera()}) {
    const cv::Matx33d K = camera_matrix(camera);
    const cv::Matx33d expected(kPinhole.px, 0, kPinhole.u0, 0, kPinhole.py, kPinhole.v0, 0, 0, 1);
    for (int i = 0; i < 9; ++i)
      EXPECT_EQ(K.val[i], expected.val[i]) << "entry " << i;
  }
}

TEST(CameraProjection, PointInFrontProjectsThroughThePinhole)
{
  std::mt19937 rng(11);
  // Points in and around the view (|X / Z|, |Y / Z| < 0.7): pixels within about 1100 px of the corner.
  std::uniform_real_distribution<double> slope(-0.7, 0.7), depth(0.05, 5.0);
  const vpCameraParameters camera = pinhole_camera();
  const cv::Matx33d K = camera_matrix(camera);
  for (int trial = 0; trial < 1000; ++trial) {
    const double Z = depth(rng), X = slope(rng) * Z, Y = slope(rng) * Z;
    double u = 0, v = 0;
    ASSERT_TRUE(project_to_pixel(camera, vpColVector({X, Y, Z}), u, v));
    EXPECT_NEAR(u, kPinhole.u0 + kPinhole.px * (X / Z), kTolerance);
    EXPECT_NEAR(v, kPinhole.v0 + kPinhole.py * (Y / Z), kTolerance);
    const cv::Vec3d h = K * cv::Vec3d(X, Y, Z);
    EXPECT_NEAR(u, h[0] / h[2], kTolerance);
    EXPECT_NEAR(v, h[1] / h[2], kTolerance);
  }
}

TEST(CameraProjection, PointAtOrBehindTheCentreHasNoPixel)
{
  for (const double Z : {0.0, 1e-10, -0.5}) {
    double u = -7, v = -8;
    EXPECT_FALSE(project_to_pixel(course_camera().parameters, vpColVector({0.1, 0.2, Z}), u, v)) << "Z " << Z;
    EXPECT_EQ(u, -7);
    EXPECT_EQ(v, -8);
  }
}

TEST(CameraProjection, PointAtDepthIsTheBackProjection)
{
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> column(-0.5, 1023.5), row(-0.5, 767.5), depth(0.05, 5.0);
  const vpCameraParameters camera = pinhole_camera();
  for (int trial = 0; trial < 1000; ++trial) {
    const cv::Point2d pixel(column(rng), row(rng));
    const double z = depth(rng);
    const vpColVector p = point_at_depth(camera, pixel, z);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[0], (pixel.x - kPinhole.u0) / kPinhole.px * z, kTolerance);
    EXPECT_NEAR(p[1], (pixel.y - kPinhole.v0) / kPinhole.py * z, kTolerance);
    EXPECT_EQ(p[2], z);
    double u = 0, v = 0;
    ASSERT_TRUE(project_to_pixel(camera, p, u, v));
    EXPECT_NEAR(u, pixel.x, kTolerance);
    EXPECT_NEAR(v, pixel.y, kTolerance);
  }
}

TEST(CameraProjection, NormalisedToPixelFollowsTheCameraModel)
{
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> coordinate(-0.6, 0.6);
  for (int trial = 0; trial < 1000; ++trial) {
    const double x = coordinate(rng), y = coordinate(rng);
    const cv::Point2d pinhole = pixel_of(pinhole_camera(), x, y);
    EXPECT_NEAR(pinhole.x, kPinhole.u0 + kPinhole.px * x, kTolerance);
    EXPECT_NEAR(pinhole.y, kPinhole.v0 + kPinhole.py * y, kTolerance);
    const double radial = 1 + kKud * (x * x + y * y);
    const cv::Point2d distorted = pixel_of(distorted_camera(), x, y);
    EXPECT_NEAR(distorted.x, kPinhole.u0 + kPinhole.px * x * radial, kTolerance);
    EXPECT_NEAR(distorted.y, kPinhole.v0 + kPinhole.py * y * radial, kTolerance);
  }
}

TEST(CameraProjection, PixelToNormalisedFollowsTheCameraModel)
{
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> column(-0.5, 1023.5), row(-0.5, 767.5);
  for (int trial = 0; trial < 1000; ++trial) {
    const cv::Point2d pixel(column(rng), row(rng));
    const double xp = (pixel.x - kPinhole.u0) / kPinhole.px, yp = (pixel.y - kPinhole.v0) / kPinhole.py;
    const cv::Point2d pinhole = normalised_of(pinhole_camera(), pixel);
    EXPECT_NEAR(pinhole.x, xp, kTolerance);
    EXPECT_NEAR(pinhole.y, yp, kTolerance);
    const double radial = 1 + kKdu * (xp * xp + yp * yp);
    const cv::Point2d undistorted = normalised_of(distorted_camera(), pixel);
    EXPECT_NEAR(undistorted.x, xp * radial, kTolerance);
    EXPECT_NEAR(undistorted.y, yp * radial, kTolerance);
    // Without distortion the two conversions are each other's inverse.
    const cv::Point2d back = pixel_of(pinhole_camera(), pinhole.x, pinhole.y);
    EXPECT_NEAR(back.x, pixel.x, kTolerance);
    EXPECT_NEAR(back.y, pixel.y, kTolerance);
  }
}

}  // namespace
}  // namespace vservo
