// SPDX-License-Identifier: GPL-2.0-or-later
// ViSP's camera XML read with its distortion model and image size, the model without distortion
// when that is the only one, and errors naming the file and the camera.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/DistortedCameraFile.h"
#include "support/ScratchDirectory.h"
#include <vservo/camera/CameraParameterFile.h>
#include <vservo/camera/Undistortion.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

using test::camera_file;
using test::kKdu;
using test::kKud;

TEST(CameraParameterFile, ReadsTheModelWithDistortionAndTheImageSize)
{
  const test::ScratchDirectory dir;
  const CameraCalibration c = load_camera_parameters(camera_file(dir, "both.xml"));
  EXPECT_EQ(c.camera.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
  EXPECT_DOUBLE_EQ(c.camera.get_px(), 823);
  EXPECT_DOUBLE_EQ(c.camera.get_v0(), 384);
  EXPECT_DOUBLE_EQ(c.camera.get_kud(), kKud);
  EXPECT_DOUBLE_EQ(c.camera.get_kdu(), kKdu);
  EXPECT_EQ(c.name, "Camera");
  EXPECT_EQ(c.width, 1024u);
  EXPECT_EQ(c.height, 768u);
  EXPECT_NO_THROW(check_calibrated_size(c, {1024, 768}, "f.png"));
  EXPECT_THROW(check_calibrated_size(c, {640, 480}, "f.png"), std::runtime_error);
}

TEST(CameraParameterFile, WithoutADistortionModelTheOtherIsUsed)
{
  const test::ScratchDirectory dir;
  const fs::path path = dir / "plain.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root><camera><name>webcam</name><model>"
                      << "<type>perspectiveProjWithoutDistortion</type><px>600</px><py>601</py><u0>320</u0>"
                      << "<v0>240</v0></model></camera></root>\n";
  const CameraCalibration c = load_camera_parameters(path, "webcam");
  EXPECT_EQ(c.camera.get_projModel(), vpCameraParameters::perspectiveProjWithoutDistortion);
  EXPECT_DOUBLE_EQ(c.camera.get_py(), 601);
  EXPECT_EQ(c.width, 0u);
  EXPECT_NO_THROW(check_calibrated_size(c, {1280, 720}, "f.png"));
  EXPECT_EQ(undistorted_pixel(c.camera, {10.25, 700.5}), cv::Point2d(10.25, 700.5));
}

TEST(CameraParameterFile, ErrorsNameTheFileAndTheCamera)
{
  const test::ScratchDirectory dir;
  const fs::path path = camera_file(dir, "named.xml");
  try {
    load_camera_parameters(path, "Other");
    FAIL() << "expected an error";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'Other'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_camera_parameters(path.parent_path() / "missing.xml"), std::runtime_error);
  const fs::path junk = path.parent_path() / "junk.xml";
  std::ofstream(junk) << "not xml";
  EXPECT_THROW(load_camera_parameters(junk), std::runtime_error);
}

}  // namespace
}  // namespace vservo
