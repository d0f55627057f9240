// SPDX-License-Identifier: GPL-2.0-or-later
// A sequence's plan: the hard spec's occluded and out-of-view frames are marked invisible.

#include <vector>

#include <gtest/gtest.h>

#include "support/SharedData.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SequencePlan.h>
#include <vservo/synth/SequenceSpec.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

TEST(SequencePlan, HardSpecHasOccludedAndOutOfViewFramesMarkedInvisible)
{
  const SequenceSpec spec = load_sequence_spec(test::source_dir() / "data" / "sequences" / "color_hard.yml");
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::color), draw_default_background());
  const std::vector<PlannedFrame> plan = plan_sequence(spec, scene, "color_hard");
  ASSERT_EQ(plan.size(), static_cast<std::size_t>(spec.frames));
  int occluded = 0, pushed = 0, invisible = 0;
  for (const PlannedFrame &f : plan) {
    occluded += f.occluded;
    pushed += f.out_of_view;
    invisible += !scene.ground_truth(f.view, f.name).visible;
    EXPECT_GE(f.view.distance_m, spec.distance_m.min);
    EXPECT_LE(f.view.distance_m, spec.distance_m.max);
  }
  EXPECT_GT(occluded, 0);
  EXPECT_GT(pushed, 0);
  EXPECT_GT(invisible, 0);
  EXPECT_EQ(plan.front().name, "color_hard_001.png");
}

}  // namespace
}  // namespace vservo
