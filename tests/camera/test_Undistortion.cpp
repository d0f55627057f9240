// SPDX-License-Identifier: GPL-2.0-or-later
// A pixel with the lens distortion removed, against ViSP's documented model written out.

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/DistortedCameraFile.h"
#include "support/ScratchDirectory.h"
#include <vservo/camera/CameraParameterFile.h>
#include <vservo/camera/Undistortion.h>

namespace vservo {
namespace {

using test::camera_file;
using test::expected_undistorted;

TEST(UndistortedPoints, FollowViSPsDistortionModel)
{
  const test::ScratchDirectory dir;
  const vpCameraParameters camera = load_camera_parameters(camera_file(dir, "model.xml")).camera;
  for (const cv::Point2d p : {cv::Point2d(512, 384), cv::Point2d(100.5, 50.25), cv::Point2d(1000, 700)}) {
    const cv::Point2d got = undistorted_pixel(camera, p), want = expected_undistorted(p);
    EXPECT_NEAR(got.x, want.x, 1e-9) << p;
    EXPECT_NEAR(got.y, want.y, 1e-9) << p;
  }
}

}  // namespace
}  // namespace vservo
