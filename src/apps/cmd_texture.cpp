// vservo texture --marker M --out FILE.png: writes a marker's artwork (or the default
// background) as the renderer uses it.

#include <filesystem>
#include <iostream>

#include <visp3/io/vpImageIo.h>

#include "apps/CommandLine.h"
#include "apps/Commands.h"
#include "sim/BackgroundTexture.h"
#include "sim/MarkerTextures.h"
#include "sim/OutputFiles.h"

namespace vservo::cli {

int run_texture(const Arguments &args)
{
  std::string names;
  for (const std::string &n : marker_kind_names())
    names += n + "|";
  CommandLine cl("texture", "Writes the artwork the simulator puts on the marker plate (250 x 250 px at 1 mm per\n"
                            "pixel, drawn by vservo) or, for 'background', the default background texture.");
  cl.value("marker", names + "background", "what to write")
      .value("texture", "IMG", "for --marker texture: the picture (default: visp-images-data Klimt)", std::nullopt,
             true)
      .value("out", "FILE", "output image; the extension selects the format (.png, .ppm, .jpg)");
  if (!cl.parse(args))
    return 0;
  std::vector<std::string> choices = marker_kind_names();
  choices.push_back("background");
  const std::string what = cl.choice("marker", choices);
  const std::filesystem::path out = cl.text("out");
  prepare_output_directory(out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path());

  const vpImage<vpRGBa> image =
      what == "background" ? draw_default_background() : make_marker_artwork(parse_marker_kind(what), cl.has("texture") ? cl.text("texture") : "").image;
  // Written under a temporary name with the same extension (it selects the format), then
  // renamed: an interrupted run never leaves a truncated image under the final name.
  const std::filesystem::path partial = out.parent_path() / ("." + out.stem().string() + ".partial" + out.extension().string());
  try {
    vpImageIo::write(image, partial.string());
  } catch (const vpException &e) {
    std::filesystem::remove(partial);
    throw std::runtime_error("cannot write '" + out.string() + "': " + e.getStringMessage());
  }
  std::filesystem::rename(partial, out);
  std::cout << "wrote " << out.string() << " (" << image.getWidth() << " x " << image.getHeight() << ")\n";
  return 0;
}

}  // namespace vservo::cli
