// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz target: the YAML reader (features/YamlFile.h, through the sequence-spec loader) either
// rejects the file with an error or returns a spec whose every value lies in its valid range.

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "FuzzTarget.h"
#include <vservo/synth/SequenceSpec.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::filesystem::path scratch = fuzz_input_file(data, size, "spec", ".yml");
  try {
    const vservo::SequenceSpec spec = vservo::load_sequence_spec(scratch);
    VSERVO_FUZZ_CHECK(spec.frames >= 1 && spec.frames <= 10000);
    VSERVO_FUZZ_CHECK(std::isfinite(spec.distance_m.min) && spec.distance_m.min >= 0.05 && spec.distance_m.max <= 2.7);
    VSERVO_FUZZ_CHECK(spec.gamma.min >= 0.01 && spec.noise_sigma.max <= 255);
    vservo::validate_sequence_spec(spec);  // throws (a failed check) if anything slipped through
  } catch (const std::runtime_error &) {
  }
  return 0;
}
