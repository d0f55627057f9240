// SPDX-License-Identifier: GPL-2.0-or-later
// vservo texture --marker M --out FILE.png: writes a marker's artwork (or the default
// background) as the renderer uses it; --print FILE.pdf writes it to print at true size.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <optional>
#include <vector>

#include <visp3/core/vpImageConvert.h>

#include "apps/Commands.h"
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/io/TaggedImage.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/PrintableMarker.h>

namespace vservo::cli {
namespace {

constexpr const char *kCaptionStart = "vservo ";

// A PDF page of ours: a PDF whose page carries our caption.
FileTell vservo_pdf()
{
  return [](const std::filesystem::path &file) {
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.rfind("%PDF-", 0) == 0 && text.find(std::string("(") + kCaptionStart) != std::string::npos;
  };
}

/// The PDF page of `artwork`, written (not yet committed) to `pdf`.
void write_print(AtomicTextFile &pdf, const vpImage<vpRGBa> &artwork, const std::string &marker)
{
  const std::string caption = kCaptionStart + marker + " marker on its " +
                              std::to_string(static_cast<int>(kMarkerPlateSizeM * 1000.0)) +
                              " mm plate: print at actual size (100 %), no fit-to-page; cut along the grey frame.";
  pdf.stream() << printable_marker_pdf(artwork, kMarkerPlateSizeM * 1000.0, caption);
}

}  // namespace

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
      .value("out", "FILE", "output image; the extension selects the format (.png, .ppm, .jpg)", std::nullopt, true)
      .value("print", "FILE.pdf",
             "the marker's artwork on an A3 PDF page at true size (the 250 mm plate) with a 100 mm ruler; "
             "print it at 100 % (docs/webcam.md)",
             std::nullopt, true);
  if (!cl.parse(args))
    return 0;
  std::vector<std::string> choices = marker_kind_names();
  choices.push_back("background");
  const std::string what = cl.choice("marker", choices);
  if (!cl.has("out") && !cl.has("print"))
    throw UsageError("texture: give --out FILE, --print FILE.pdf or both");
  if (cl.has("texture") && what != "texture")
    throw UsageError("texture: --texture is for --marker texture (the picture its plate shows), not '" + what + "'");
  if (cl.has("print") && what == "background")
    throw UsageError("texture: --print is for markers; 'background' is the simulator's wall");
  if (cl.has("out")) {
    const std::filesystem::path out = cl.text("out");
    if (!is_taggable_image_name(out))
      throw UsageError("texture: --out " + out.string() + ": the extension must be .png, .ppm, .jpg or .jpeg");
    check_replaceable(out, image_kind(out.filename().string()), "vservo texture", "--out");
  }
  if (cl.has("print")) {
    const std::filesystem::path print = cl.text("print");
    if (print.extension() != ".pdf")
      throw UsageError("texture: --print writes a PDF; FILE must end in .pdf, got '" + print.string() + "'");
    check_replaceable(print, {print.filename().string(), vservo_pdf(), "a PDF page vservo printed"}, "vservo texture",
                      "--print");
  }

  const vpImage<vpRGBa> image =
      what == "background" ? draw_default_background() : make_marker_artwork(parse_marker_kind(what), cl.has("texture") ? cl.text("texture") : "").image;
  // The page and the image are one set: both written before either replaces an earlier one.
  std::optional<AtomicTextFile> pdf;
  std::optional<AtomicFile> picture;
  std::vector<AtomicFile *> set;
  if (cl.has("print")) {
    write_print(pdf.emplace(cl.text("print")), image, what);
    set.push_back(&*pdf);
  }
  if (cl.has("out")) {
    cv::Mat bgr;
    vpImageConvert::convert(image, bgr);
    const std::vector<unsigned char> bytes = encode_tagged_image(bgr, std::filesystem::path(cl.text("out")).extension().string());
    picture.emplace(cl.text("out"));
    picture->stream().write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    set.push_back(&*picture);
  }
  commit_all(set);
  if (pdf) {
    const double side_mm = kMarkerPlateSizeM * 1000.0;
    std::cout << "wrote " << pdf->path().string() << " (" << side_mm << " x " << side_mm << " mm on A3 at 100 %)\n";
  }
  if (picture)
    std::cout << "wrote " << picture->path().string() << " (" << image.getWidth() << " x " << image.getHeight() << ")\n";
  return 0;
}

}  // namespace vservo::cli
