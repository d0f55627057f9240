// SPDX-License-Identifier: GPL-2.0-or-later
// Sequence specs: every committed spec loads and each marker has an easy and a hard one; errors
// name the file and the key.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SequenceSpec.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

TEST(SequenceSpec, EveryCommittedSpecLoadsAndEachMarkerHasEasyAndHard)
{
  const fs::path dir = test::source_dir() / "data" / "sequences";
  for (const std::string &marker : marker_kind_names())
    for (const char *level : {"easy", "hard"}) {
      const fs::path path = dir / (marker + "_" + level + ".yml");
      ASSERT_TRUE(fs::exists(path)) << path;
      const SequenceSpec spec = load_sequence_spec(path);
      EXPECT_LE(spec.frames, 60) << path << ": keep sequences quick to render";
      if (std::string(level) == "hard") {
        EXPECT_GT(spec.occlusion_probability, 0.0) << path;
        EXPECT_GT(spec.out_of_view_probability, 0.0) << path;
        EXPECT_GT(spec.motion_blur_px.max, 0.0) << path;
        EXPECT_GT(spec.gradient.max, 0.0) << path;
        EXPECT_EQ(spec.background, "clutter") << path;
      }
    }
}

TEST(SequenceSpec, ErrorsNameTheFileAndTheKey)
{
  const test::ScratchDirectory dir;
  const auto message = [&](const std::string &body) {
    try {
      load_sequence_spec(test::write_file(dir / "bad.yml", "%YAML:1.0\n" + body));
    } catch (const std::runtime_error &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("frame: 3\n").find("unknown key 'frame'"), std::string::npos);
  EXPECT_NE(message("tilt_x_deg: [30, 10]\n").find("key 'tilt_x_deg'"), std::string::npos);
  EXPECT_NE(message("distance_m: [0.5, 0.6, 0.7]\n").find("two numbers"), std::string::npos);
  EXPECT_NE(message("frames: 0\n").find("key 'frames'"), std::string::npos);
  EXPECT_NE(message("jpeg_quality: [0, 50]\n").find("key 'jpeg_quality'"), std::string::npos);
  EXPECT_NE(message("gain: high\n").find("key 'gain'"), std::string::npos);
  EXPECT_NE(message("frames: 3\n").find("no error"), std::string::npos);
  try {
    load_sequence_spec(dir / "missing.yml");
    ADD_FAILURE() << "a missing spec must throw";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("missing.yml"), std::string::npos);
  }
}

}  // namespace
}  // namespace vservo
