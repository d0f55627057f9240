// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz target: the motion-file parser either rejects the input with an error or returns
// only finite poses.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "FuzzTarget.h"
#include <vservo/sim/MotionFile.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
  try {
    const vservo::MarkerMotion motion = vservo::parse_motion(in, "fuzz");
    VSERVO_FUZZ_CHECK(!motion.poses.empty());
    VSERVO_FUZZ_CHECK(motion.poses.size() == motion.world_T_marker.size());
    for (const vservo::XyzRpy &pose : motion.poses)
      for (const double value : pose)
        VSERVO_FUZZ_CHECK(std::isfinite(value));
  } catch (const std::runtime_error &) {
  }
  return 0;
}
