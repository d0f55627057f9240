// SPDX-License-Identifier: GPL-2.0-or-later
// vservo synth: renders a synthetic marker sequence from a spec (data/sequences/*.yml) with
// its exact ground truth in the format of the real sequences.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/Commands.h"
#include "apps/ShareDirectory.h"
#include <vservo/core/TextList.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/io/TaggedImage.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SequenceLog.h>
#include <vservo/synth/SequencePlan.h>
#include <vservo/synth/SequenceSpec.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo::cli {

int run_synth(const Arguments &args)
{
  const std::string markers = join_list(marker_kind_names(), "|");
  CommandLine cl("synth",
                 "Renders the synthetic sequence a spec describes (data/sequences/*.yml; format in\n"
                 "data/sequences/README.md): 1024 x 768 PNG frames DIR/<spec name>_NNN.png, their exact ground\n"
                 "truth DIR/ground_truth.csv in the format of ../shared/data/real/ground_truth/ (trusted = visible,\n"
                 "H exact, ecc empty) and DIR/conditions.csv (each frame's view and imaging conditions).\n"
                 "The same spec always gives the same frames, byte for byte.");
  cl.value("marker", markers, "marker artwork (the project's own; its reference points define the ground truth)")
      .value("spec", "FILE.yml", "sequence spec: a YAML file, or a shipped spec's name (color_easy, texture_hard, ...: the sequences/ folder of vservo --data-dir)")
      .standard_input()
      .value("texture", "IMG", "marker artwork instead of the project's own (reference points scaled to its size)", "",
             true)
      .value("background", "IMG", "background texture instead of the spec's", "", true)
      .value("frames", "N", "render only the first N frames of the sequence (the same frames as a full run)",
             std::nullopt, true)
      .within({1, 10000, ""})
      .value("out", "DIR", "output directory");
  if (!cl.parse(args))
    return 0;
  const MarkerKind kind = parse_marker_kind(cl.choice("marker", marker_kind_names()));
  const std::filesystem::path spec_path = data_file_argument(cl.text("spec"), "sequences", ".yml", "--spec");
  const SequenceSpec spec = load_sequence_spec(spec_path);
  const long first_frames = cl.has("frames") ? cl.integer("frames") : 0;  // 0: all
  const std::filesystem::path dir = cl.text("out");
  OutputDirectory out(dir, "vservo synth", synth_output_kinds());

  SyntheticScene scene(course_camera(), make_marker_artwork(kind, cl.text("texture")),
                       cl.text("background").empty() ? sequence_background(spec, spec_path.parent_path())
                                                      : load_background(cl.text("background")));
  std::vector<PlannedFrame> plan = plan_sequence(spec, scene, spec_path.stem().string());
  if (first_frames > 0)
    plan.resize(std::min(plan.size(), static_cast<std::size_t>(first_frames)));

  std::vector<GroundTruthFrame> truth;
  AtomicTextFile conditions(out.file("conditions.csv"));
  conditions.stream() << conditions_header() << '\n';
  std::size_t visible = 0, occluded = 0, out_of_view = 0;
  auto last_progress = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const SyntheticFrame frame = scene.render(plan[k].view, plan[k].conditions, k, plan[k].name);
    write_tagged_image(out.file(plan[k].name), frame.image);
    write_conditions_row(conditions.stream(), plan[k], frame.truth);
    truth.push_back(frame.truth);
    visible += frame.truth.visible ? 1 : 0;
    occluded += plan[k].occluded ? 1 : 0;
    out_of_view += plan[k].out_of_view ? 1 : 0;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress > std::chrono::seconds(2) || k + 1 == plan.size()) {
      std::cerr << "synth: " << k + 1 << " / " << plan.size() << " frames rendered\n";
      last_progress = now;
    }
  }
  AtomicTextFile gt(out.file("ground_truth.csv"));
  write_ground_truth(gt.stream(), truth);
  gt.commit();
  conditions.commit();
  out.commit();
  std::cerr << "synth: " << plan.size() << " frames of " << marker_kind_name(kind) << " (" << visible << " visible, "
            << occluded << " occluded, " << out_of_view << " moved onto the border) in " << dir.string()
            << "; ground truth " << (dir / "ground_truth.csv").string() << '\n';
  return 0;
}

}  // namespace vservo::cli
