// vservo make-motion: the project's own motion files, from its path generator.

#include <filesystem>
#include <iostream>
#include <vector>

#include "apps/CommandLine.h"
#include "apps/Commands.h"
#include "robot/PoseConversion.h"
#include "sim/MotionFile.h"
#include "sim/MotionGenerator.h"
#include "sim/OutputFiles.h"
#include "sim/Scene.h"

namespace vservo::cli {

int run_make_motion(const Arguments &args)
{
  CommandLine cl("make-motion", "Writes DIR/slow.txt, DIR/medium.txt and DIR/fast.txt: the project's marker path\n"
                                "(translation and rotation segments from the marker start pose) sampled into\n"
                                "500, 166 and 49 poses, like the course's slow, medium and fast motions.");
  cl.value("out", "DIR", "output directory", "data/motions");
  if (!cl.parse(args))
    return 0;
  const std::filesystem::path out_dir = cl.text("out");
  const std::pair<const char *, int> speeds[] = {{"slow", 500}, {"medium", 166}, {"fast", 49}};
  std::vector<OutputKind> kinds;
  for (const auto &[name, count] : speeds)
    kinds.push_back({std::string(name) + ".txt", motion_file(), "a motion file"});
  OutputDirectory out(out_dir, "vservo make-motion", kinds);
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  for (const auto &[name, count] : speeds) {
    AtomicTextFile file(out.file(std::string(name) + ".txt"));
    write_motion(file.stream(), sample_motion(start, project_motion_path(), count));
    file.commit();
  }
  out.commit();
  for (const auto &[name, count] : speeds)
    std::cout << "wrote " << (out_dir / (std::string(name) + ".txt")).string() << " (" << count << " poses)\n";
  return 0;
}

}  // namespace vservo::cli
