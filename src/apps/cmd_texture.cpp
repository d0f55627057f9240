// vservo texture --marker M --out FILE.png: writes a marker's artwork (or the default
// background) as the renderer uses it.

#include <filesystem>
#include <iostream>

#include <visp3/core/vpImageConvert.h>

#include "apps/CommandLine.h"
#include "apps/Commands.h"
#include "sim/BackgroundTexture.h"
#include "sim/MarkerTextures.h"
#include "sim/OutputFiles.h"
#include "sim/TaggedImage.h"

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
      .value("out", "FILE", "output image; the extension selects the format (.png, .ppm, .jpg, .jpeg)");
  if (!cl.parse(args))
    return 0;
  std::vector<std::string> choices = marker_kind_names();
  choices.push_back("background");
  const std::string what = cl.choice("marker", choices);
  const std::filesystem::path out = cl.text("out");
  if (!is_taggable_image_name(out))
    throw UsageError("texture: --out " + out.string() + ": the extension must be .png, .ppm, .jpg or .jpeg");
  check_replaceable(out, image_kind(out.filename().string()), "vservo texture", "--out");

  const vpImage<vpRGBa> image =
      what == "background" ? draw_default_background() : make_marker_artwork(parse_marker_kind(what), cl.has("texture") ? cl.text("texture") : "").image;
  cv::Mat bgr;
  vpImageConvert::convert(image, bgr);
  write_tagged_image(out, bgr);
  std::cout << "wrote " << out.string() << " (" << image.getWidth() << " x " << image.getHeight() << ")\n";
  return 0;
}

}  // namespace vservo::cli
