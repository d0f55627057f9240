#include <vservo/sim/MarkerTextures.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <vservo/core/NameTable.h>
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

double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

double pixel_overlap(const Bar &bar, int i, int j)
{
  return overlap(bar.x0, bar.x1, j - 0.5, j + 0.5) * overlap(bar.y0, bar.y1, i - 0.5, i + 0.5);
}

// Black bars on white with the exact covered area of every pixel (no sampling bias, so the
// lines' sub-pixel positions are exact). Vertical bars do not overlap each other, nor do
// horizontal ones; where a vertical and a horizontal bar cross the overlap counts once.
vpImage<vpRGBa> draw_bars(const std::vector<Bar> &vertical, const std::vector<Bar> &horizontal)
{
  vpImage<vpRGBa> image(kArtworkSizePx, kArtworkSizePx);
  for (int i = 0; i < kArtworkSizePx; ++i) {
    for (int j = 0; j < kArtworkSizePx; ++j) {
      double dark = 0.0;
      for (const Bar &v : vertical)
        dark += pixel_overlap(v, i, j);
      for (const Bar &h : horizontal) {
        dark += pixel_overlap(h, i, j);
        for (const Bar &v : vertical)
          dark -= pixel_overlap({std::max(v.x0, h.x0), std::min(v.x1, h.x1), std::max(v.y0, h.y0), std::min(v.y1, h.y1)},
                                i, j);
      }
      const auto grey = static_cast<unsigned char>(std::lround(255.0 * (1.0 - std::min(1.0, dark))));
      image[i][j] = vpRGBa(grey, grey, grey, 255);
    }
  }
  return image;
}

// The course's line artwork stops 1.3 px short of the plate's top/left edge and 1.8 px of
// the bottom/right one (measured on Marker2a/2b).
constexpr double kLineStart = 1.3;
constexpr double kLineEnd = 247.7;

const std::array<cv::Point2d, 4> kColorDiscCentres{cv::Point2d(70, 71.5), cv::Point2d(175.5, 71.5),
                                                  cv::Point2d(175.5, 177), cv::Point2d(70, 177)};
constexpr double kColorDiscRadius = 35.0;

const std::array<cv::Point2d, 4> kThinlineCorners{cv::Point2d(36.503, 36.503), cv::Point2d(212.497, 36.503),
                                                 cv::Point2d(212.497, 212.497), cv::Point2d(36.503, 212.497)};
const std::array<cv::Point2d, 4> kThicklineCorners{cv::Point2d(51.99, 36.46), cv::Point2d(212.54, 36.46),
                                                  cv::Point2d(212.54, 212.54), cv::Point2d(51.99, 212.54)};

// tag36h11 is 10 x 10 cells including its white border: 25 px per cell on 250 px, the
// black square spans cells 1..8, i.e. the pixel edges 24.5 .. 224.5.
constexpr int kTagCells = 10;
constexpr double kTagBlackFrom = 24.5;
constexpr double kTagBlackTo = 224.5;

std::array<cv::Point2d, 4> reference_points_250(MarkerKind kind)
{
  switch (kind) {
  case MarkerKind::color:
    return kColorDiscCentres;
  case MarkerKind::thinline:
    return kThinlineCorners;
  case MarkerKind::thickline:
    return kThicklineCorners;
  case MarkerKind::apriltag:
    // The apriltag library's corner order (AprilTagMarkerDetector.h): for the tag upright,
    // bottom-left, bottom-right, top-right, top-left.
    return {cv::Point2d(kTagBlackFrom, kTagBlackTo), cv::Point2d(kTagBlackTo, kTagBlackTo),
            cv::Point2d(kTagBlackTo, kTagBlackFrom), cv::Point2d(kTagBlackFrom, kTagBlackFrom)};
  case MarkerKind::texture:
    return {cv::Point2d(0, 0), cv::Point2d(250, 0), cv::Point2d(250, 250), cv::Point2d(0, 250)};
  }
  throw std::logic_error("unhandled marker kind");
}

}  // namespace

namespace {

constexpr NameTable<MarkerKind, 5> kMarkerKindNames{{{MarkerKind::color, "color"},
                                                     {MarkerKind::thinline, "thinline"},
                                                     {MarkerKind::thickline, "thickline"},
                                                     {MarkerKind::texture, "texture"},
                                                     {MarkerKind::apriltag, "apriltag"}}};

}  // namespace

std::vector<std::string> marker_kind_names() { return kMarkerKindNames.names(); }

MarkerKind parse_marker_kind(const std::string &name) { return kMarkerKindNames.parse(name, "marker", "valid markers"); }

std::string marker_kind_name(MarkerKind kind) { return kMarkerKindNames.name_of(kind); }

vpImage<vpRGBa> draw_color_marker()
{
  return draw_supersampled(kArtworkSizePx, [](double x, double y) {
    for (std::size_t k = 0; k < kColorDiscCentres.size(); ++k) {
      if (std::hypot(x - kColorDiscCentres[k].x, y - kColorDiscCentres[k].y) <= kColorDiscRadius)
        return k == 0 ? Rgb{255, 0, 0} : Rgb{0, 0, 255};
    }
    return Rgb{0, 255, 0};
  });
}

vpImage<vpRGBa> draw_thinline_marker()
{
  constexpr double half = 1.0;  // 2 px wide
  std::vector<Bar> vertical, horizontal;
  for (const double x : {36.503, 71.72, 212.497})
    vertical.push_back({x - half, x + half, kLineStart, kLineEnd});
  for (const double y : {36.503, 212.497})
    horizontal.push_back({kLineStart, kLineEnd, y - half, y + half});
  return draw_bars(vertical, horizontal);
}

vpImage<vpRGBa> draw_thickline_marker()
{
  constexpr double half = 6.95 / 2;
  const std::vector<Bar> vertical{{34.26, 69.72, kLineStart, kLineEnd}, {212.54 - half, 212.54 + half, kLineStart, kLineEnd}};
  std::vector<Bar> horizontal;
  for (const double y : {36.46, 212.54})
    horizontal.push_back({kLineStart, kLineEnd, y - half, y + half});
  return draw_bars(vertical, horizontal);
}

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
  if (cells->width != kTagCells || cells->height != kTagCells) {
    image_u8_destroy(cells);
    throw std::logic_error("apriltag_to_image gave an unexpected tag36h11 size");
  }
  constexpr int cell_px = kArtworkSizePx / kTagCells;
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

std::string default_texture_path() { return "/usr/share/visp-images-data/ViSP-images/Klimt/Klimt.ppm"; }

MarkerArtwork with_reference_points(MarkerKind kind, vpImage<vpRGBa> image)
{
  const double sx = image.getWidth() / static_cast<double>(kArtworkSizePx);
  const double sy = image.getHeight() / static_cast<double>(kArtworkSizePx);
  MarkerArtwork artwork;
  artwork.image = std::move(image);
  cv::Point2d sum(0, 0);
  for (const cv::Point2d &p : reference_points_250(kind)) {
    artwork.reference_points.emplace_back(p.x * sx, p.y * sy);
    sum += artwork.reference_points.back();
  }
  artwork.center = sum / 4.0;
  return artwork;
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
    return with_reference_points(kind, read_colour_image(default_texture_path(), "marker texture"));
  }
  throw std::logic_error("unhandled marker kind");
}

}  // namespace vservo
