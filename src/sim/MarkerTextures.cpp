// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/MarkerTextures.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <vservo/features/apriltag/AprilTagMarkerLayout.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/linegrid/LineGridMarker.h>
#include <vservo/features/texture/TextureMarkerDetector.h>
#include <vservo/io/ImageFile.h>

namespace vservo {
namespace {

struct Rgb {
  double r, g, b;
};

// 16 x 16 samples per pixel for curved shapes: the discs' coverage-weighted centroids are
// their true centres to ~0.01 px.
constexpr int kSupersampling = 16;

vpImage<vpRGBa> draw_supersampled(int size, const std::function<Rgb(double x, double y)> &colour_at)
{
  vpImage<vpRGBa> image(static_cast<unsigned>(size), static_cast<unsigned>(size));
  const double step = 1.0 / kSupersampling;
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < size; ++j) {
      Rgb sum{0, 0, 0};
      for (int si = 0; si < kSupersampling; ++si) {
        for (int sj = 0; sj < kSupersampling; ++sj) {
          const Rgb c = colour_at(j - 0.5 + (sj + 0.5) * step, i - 0.5 + (si + 0.5) * step);
          sum.r += c.r;
          sum.g += c.g;
          sum.b += c.b;
        }
      }
      const double n = kSupersampling * kSupersampling;
      image[i][j] = vpRGBa(static_cast<unsigned char>(std::lround(sum.r / n)),
                           static_cast<unsigned char>(std::lround(sum.g / n)),
                           static_cast<unsigned char>(std::lround(sum.b / n)), 255);
    }
  }
  return image;
}

// An axis-aligned dark rectangle of the line artwork (artwork coordinates, inclusive).
struct Bar {
  double x0, x1, y0, y1;
};

// How dark pixel k is, along one axis, under a bar covering [a0, a1] (at least 2 px long):
// 1 inside, 0 outside, and where an edge crosses the pixel the value whose linear
// interpolation with the neighbouring pixel passes one half exactly at the edge. The line
// detectors place an edge where the profile crosses half-way, and the renderer interpolates
// the artwork bilinearly: so the rendered edges lie where the marker's definition puts them.
// (The pixel's covered fraction, exact in area, moves that crossing by up to 0.08 px when an
// edge falls mid-pixel.)
double darkness(double a0, double a1, int k)
{
  // Darkness of the pixel holding an edge at `t` px from its centre with the bar on the + side.
  const auto at_edge = [](double t) { return t < 0.0 ? 0.5 / (1.0 + t) : (0.5 - t) / (1.0 - t); };
  if (a1 <= a0)
    return 0.0;
  if (a0 >= k - 0.5 && a0 < k + 0.5)
    return at_edge(a0 - k);
  if (a1 > k - 0.5 && a1 <= k + 0.5)
    return at_edge(k - a1);
  return a0 < k && k < a1 ? 1.0 : 0.0;
}

double pixel_darkness(const Bar &bar, int i, int j) { return darkness(bar.x0, bar.x1, j) * darkness(bar.y0, bar.y1, i); }

// Black bars on white, each pixel as dark as darkness() says. Vertical bars do not overlap
// each other, nor do horizontal ones; where a vertical and a horizontal bar cross the overlap
// counts once.
vpImage<vpRGBa> draw_bars(const std::vector<Bar> &vertical, const std::vector<Bar> &horizontal)
{
  vpImage<vpRGBa> image(kArtworkSizePx, kArtworkSizePx);
  for (int i = 0; i < kArtworkSizePx; ++i) {
    for (int j = 0; j < kArtworkSizePx; ++j) {
      double dark = 0.0;
      for (const Bar &v : vertical)
        dark += pixel_darkness(v, i, j);
      for (const Bar &h : horizontal) {
        dark += pixel_darkness(h, i, j);
        for (const Bar &v : vertical)
          dark -= pixel_darkness({std::max(v.x0, h.x0), std::min(v.x1, h.x1), std::max(v.y0, h.y0), std::min(v.y1, h.y1)},
                                 i, j);
      }
      const auto grey = static_cast<unsigned char>(std::lround(255.0 * (1.0 - std::min(1.0, dark))));
      image[i][j] = vpRGBa(grey, grey, grey, 255);
    }
  }
  return image;
}

// A stripe of the line artwork as the bar it covers, over the extent of the marker's lines.
Bar stripe_bar(const Stripe &stripe, const LineGridMarker &marker)
{
  const double from = stripe.center - 0.5 * stripe.width, to = stripe.center + 0.5 * stripe.width;
  return stripe.vertical ? Bar{from, to, marker.line_begin, marker.line_end}
                         : Bar{marker.line_begin, marker.line_end, from, to};
}

vpImage<vpRGBa> draw_line_grid(const LineGridMarker &marker)
{
  std::vector<Bar> vertical, horizontal;
  for (const Stripe &stripe : marker.stripes)
    (stripe.vertical ? vertical : horizontal).push_back(stripe_bar(stripe, marker));
  return draw_bars(vertical, horizontal);
}

}  // namespace

vpImage<vpRGBa> draw_color_marker()
{
  return draw_supersampled(kArtworkSizePx, [](double x, double y) {
    const std::array<cv::Point2d, 4> &centres = color_marker::kArtworkPoints;
    for (std::size_t k = 0; k < centres.size(); ++k) {
      if (std::hypot(x - centres[k].x, y - centres[k].y) <= color_marker::kDiscRadius)
        return k == 0 ? Rgb{255, 0, 0} : Rgb{0, 0, 255};
    }
    return Rgb{0, 255, 0};
  });
}

vpImage<vpRGBa> draw_thinline_marker() { return draw_line_grid(thin_line_marker()); }

vpImage<vpRGBa> draw_thickline_marker() { return draw_line_grid(thick_line_marker()); }

vpImage<vpRGBa> draw_apriltag_marker(int id)
{
  apriltag_family_t *family = tag36h11_create();
  if (id < 0 || static_cast<uint32_t>(id) >= family->ncodes) {
    const uint32_t count = family->ncodes;
    tag36h11_destroy(family);
    throw std::invalid_argument("AprilTag 36h11 id must be in 0.." + std::to_string(count - 1) + ", got " +
                                std::to_string(id));
  }
  image_u8_t *cells = apriltag_to_image(family, id);
  tag36h11_destroy(family);
  if (cells->width != apriltag_marker::kTagCells || cells->height != apriltag_marker::kTagCells) {
    image_u8_destroy(cells);
    throw std::logic_error("apriltag_to_image gave an unexpected tag36h11 size");
  }
  constexpr int cell_px = kArtworkSizePx / apriltag_marker::kTagCells;
  vpImage<vpRGBa> image(kArtworkSizePx, kArtworkSizePx);
  for (int i = 0; i < kArtworkSizePx; ++i) {
    for (int j = 0; j < kArtworkSizePx; ++j) {
      const unsigned char grey = cells->buf[(i / cell_px) * cells->stride + j / cell_px];
      image[i][j] = vpRGBa(grey, grey, grey, 255);
    }
  }
  image_u8_destroy(cells);
  return image;
}

MarkerArtwork make_marker_artwork(MarkerKind kind, const std::string &texture_path)
{
  if (!texture_path.empty())
    return with_reference_points(kind, read_colour_image(texture_path, "marker texture"));
  switch (kind) {
  case MarkerKind::color:
    return with_reference_points(kind, draw_color_marker());
  case MarkerKind::thinline:
    return with_reference_points(kind, draw_thinline_marker());
  case MarkerKind::thickline:
    return with_reference_points(kind, draw_thickline_marker());
  case MarkerKind::apriltag:
    return with_reference_points(kind, draw_apriltag_marker());
  case MarkerKind::texture:
    return with_reference_points(kind, read_colour_image(default_texture_reference(), "marker texture"));
  }
  throw std::logic_error("unhandled marker kind");
}

}  // namespace vservo
