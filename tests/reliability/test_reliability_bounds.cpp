// SPDX-License-Identifier: GPL-2.0-or-later
// Requests of absurd size are refused before any work, in one line that names the count and
// what to change: more than kMaxWorkItems sweep runs, sensitivity views or motion poses.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include <vservo/core/ValidRange.h>
#include <vservo/sim/MotionFile.h>

namespace vservo {
namespace {

TEST(ReliabilityBounds, AbsurdRequestsAreRefusedBeforeAnyWork)
{
  const test::ScratchDirectory dir("bounds");
  const std::string motion = std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt";
  std::size_t tried = 0, failures = 0;
  const auto expect_refused = [&](const std::string &args, const std::string &count, const std::string &option) {
    ++tried;
    const test::CommandResult run = test::run_vservo(args);
    const bool ok = run.exit_code == 2 && std::count(run.output.begin(), run.output.end(), '\n') == 1 &&
                    run.output.find(count) != std::string::npos && run.output.find(option) != std::string::npos &&
                    !std::filesystem::exists(dir / "out");
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok) << args << ": " << run.output;
  };
  // 10000 values of dt for each of 3 point counts and 4 motions.
  expect_refused("sweep --motion " + motion + " --motion " + motion + " --motion " + motion + " --motion " + motion +
                     " --points 1,2,3 --dt-from 10 --dt-step 0.001 --out '" + (dir / "out").string() + "'",
                 "120000 runs", "--dt-step");
  expect_refused("sensitivity --marker all --samples 1000 --out '" + (dir / "out").string() + "'", "views",
                 "--samples");

  std::ostringstream poses;
  for (long k = 0; k <= kMaxWorkItems; ++k)
    poses << "0 0 1 0 0 0\n";
  std::istringstream in(poses.str());
  ++tried;
  try {
    parse_motion(in, "long.txt");
    ++failures;
    ADD_FAILURE() << "a motion of more than " << kMaxWorkItems << " poses was accepted";
  } catch (const std::runtime_error &e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("long.txt:" + std::to_string(kMaxWorkItems + 1) + ": more than"), std::string::npos)
        << message;
  }
  std::cout << "checked " << tried << " requests of absurd size (sweep runs, sensitivity views, motion poses): "
            << "refused before any work, naming the count and what to change, " << failures << " failures\n";
}

}  // namespace
}  // namespace vservo
