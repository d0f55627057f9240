// SPDX-License-Identifier: GPL-2.0-or-later
// The sensitivity study's factors and samples: the issue's ranges with their nominal values,
// and samples deterministic, jittered and setting the factor exactly.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/sim/BackgroundTexture.h>
#include <vservo/synth/SensitivitySweep.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

TEST(SensitivityFactors, CoverTheIssuesRangesAndSweepTheirNominal)
{
  const std::vector<SensitivityFactor> factors = sensitivity_factors();
  ASSERT_EQ(factors.size(), 13u);
  const auto range = [&](const std::string &name) {
    const SensitivityFactor f = sensitivity_factor(name);
    EXPECT_NE(std::find(f.values.begin(), f.values.end(), f.nominal), f.values.end()) << name;
    return std::make_pair(*std::min_element(f.values.begin(), f.values.end()),
                          *std::max_element(f.values.begin(), f.values.end()));
  };
  EXPECT_EQ(range("roll_deg"), std::make_pair(0.0, 360.0));
  EXPECT_EQ(range("tilt_x_deg"), std::make_pair(0.0, 85.0));
  EXPECT_EQ(range("tilt_y_deg"), std::make_pair(0.0, 85.0));
  EXPECT_EQ(range("distance_m"), std::make_pair(0.15, 2.5));
  EXPECT_EQ(range("gain"), std::make_pair(0.1, 3.0));
  EXPECT_EQ(range("blur_sigma_px"), std::make_pair(0.0, 6.0));
  EXPECT_EQ(range("motion_blur_px"), std::make_pair(0.0, 40.0));
  EXPECT_EQ(range("noise_sigma"), std::make_pair(0.0, 40.0));
  EXPECT_EQ(range("jpeg_quality"), std::make_pair(5.0, 100.0));
  range("gamma");
  range("gradient");
  range("position_u");
  range("position_v");
  EXPECT_THROW(sensitivity_factor("tilt"), std::invalid_argument);
}

TEST(SensitivitySamples, AreDeterministicJitteredAndSetTheFactorExactly)
{
  const SensitivityFactor tilt = sensitivity_factor("tilt_x_deg");
  const std::vector<SensitivitySample> a = sensitivity_samples(tilt, 4, 5, 1), b = sensitivity_samples(tilt, 4, 5, 1);
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].view.tilt_x_deg, 40.0);
    EXPECT_EQ(a[k].view.tilt_y_deg, b[k].view.tilt_y_deg);
    EXPECT_EQ(a[k].conditions.sensor.noise_seed, b[k].conditions.sensor.noise_seed);
    EXPECT_LE(std::abs(a[k].view.tilt_y_deg), 2.0);
    EXPECT_LE(cv::norm(a[k].view.centre_px - cv::Point2d(512, 384)), 4.0 * std::sqrt(2.0));
    EXPECT_NEAR(a[k].view.distance_m, 0.5, 0.005);
  }
  EXPECT_NE(a[0].view.tilt_y_deg, a[1].view.tilt_y_deg);
  EXPECT_NE(sensitivity_samples(tilt, 4, 5, 2)[0].view.tilt_y_deg, a[0].view.tilt_y_deg);
  // Position: one sample per grid point of the other coordinate, all of the plate in view.
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::texture), draw_default_background());
  for (const std::string name : {"position_u", "position_v"}) {
    const SensitivityFactor f = sensitivity_factor(name);
    for (std::size_t v = 0; v < f.values.size(); ++v) {
      const std::vector<SensitivitySample> s = sensitivity_samples(f, v, 5, 1);
      ASSERT_EQ(s.size(), f.cross_grid.size());
      for (const SensitivitySample &sample : s) {
        EXPECT_EQ(name == "position_u" ? sample.view.centre_px.x : sample.view.centre_px.y, f.values[v]);
        EXPECT_TRUE(scene.ground_truth(sample.view, "f").visible) << name << " = " << f.values[v];
      }
    }
  }
}

}  // namespace
}  // namespace vservo
