// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/PrintableMarker.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

// Neither ViSP nor OpenCV writes PDF, and OpenCV's PNG writer cannot record a physical
// resolution (no pHYs chunk); a PDF page of fixed size with one image is a few objects.

namespace vservo {
namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

/// A PDF literal string: ( ) and \ escaped; non-ASCII is refused (the base-14 font's
/// encoding would not show it as written).
std::string pdf_string(const std::string &text)
{
  std::string out = "(";
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
      throw std::invalid_argument("PDF caption: only printable ASCII is supported");
    if (c == '(' || c == ')' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + ")";
}

std::string rgb_samples(const vpImage<vpRGBa> &artwork)
{
  std::string samples;
  samples.reserve(static_cast<std::size_t>(artwork.getSize()) * 3);
  for (unsigned i = 0; i < artwork.getHeight(); ++i)
    for (unsigned j = 0; j < artwork.getWidth(); ++j) {
      const vpRGBa &p = artwork[i][j];
      samples += static_cast<char>(p.R);
      samples += static_cast<char>(p.G);
      samples += static_cast<char>(p.B);
    }
  return samples;
}

/// The page's drawing operators (points, origin bottom-left).
std::string page_content(double side_mm, const std::string &caption)
{
  const double page_w = kPrintPageWidthMm * kPointsPerMm, page_h = kPrintPageHeightMm * kPointsPerMm;
  const double side = side_mm * kPointsPerMm;
  const double x = (page_w - side) / 2.0, y = (page_h - side) / 2.0;
  const double gap = 1.0 * kPointsPerMm;
  std::string c;
  c += "q " + number(side) + " 0 0 " + number(side) + " " + number(x) + " " + number(y) + " cm /Marker Do Q\n";
  c += "q 0.6 G 0.3 w " + number(x - gap) + " " + number(y - gap) + " " + number(side + 2 * gap) + " " +
       number(side + 2 * gap) + " re S Q\n";
  // The ruler: 100 mm with a tick every 10 mm, 15 mm under the plate.
  const double ruler_y = y - 15.0 * kPointsPerMm, tick = 2.0 * kPointsPerMm;
  c += "q 0 G 0.5 w " + number(x) + " " + number(ruler_y) + " m " + number(x + 100.0 * kPointsPerMm) + " " +
       number(ruler_y) + " l S\n";
  for (int mm = 0; mm <= 100; mm += 10)
    c += number(x + mm * kPointsPerMm) + " " + number(ruler_y) + " m " + number(x + mm * kPointsPerMm) + " " +
         number(ruler_y + (mm % 50 == 0 ? 2 * tick : tick)) + " l S\n";
  c += "Q\n";
  c += "BT /Caption 10 Tf " + number(x + 105.0 * kPointsPerMm) + " " + number(ruler_y) + " Td " +
       pdf_string("100 mm: measure it to check the print scale") + " Tj ET\n";
  c += "BT /Caption 10 Tf " + number(x) + " " + number(ruler_y - 8.0 * kPointsPerMm) + " Td " + pdf_string(caption) +
       " Tj ET\n";
  return c;
}

}  // namespace

std::string printable_marker_pdf(const vpImage<vpRGBa> &artwork, double side_mm, const std::string &caption)
{
  if (artwork.getWidth() == 0 || artwork.getHeight() == 0)
    throw std::invalid_argument("printable marker: empty artwork");
  if (!(side_mm > 0.0 && side_mm <= kPrintPageWidthMm - 10.0))
    throw std::invalid_argument("printable marker: side " + number(side_mm) + " mm does not fit the page");
  const std::string content = page_content(side_mm, caption);
  const std::string samples = rgb_samples(artwork);
  const std::vector<std::string> objects{
      "<< /Type /Catalog /Pages 2 0 R /ViewerPreferences << /PrintScaling /None >> >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + number(kPrintPageWidthMm * kPointsPerMm) + " " +
          number(kPrintPageHeightMm * kPointsPerMm) +
          "] /Resources << /XObject << /Marker 4 0 R >> /Font << /Caption 5 0 R >> >> /Contents 6 0 R >>",
      "<< /Type /XObject /Subtype /Image /Width " + std::to_string(artwork.getWidth()) + " /Height " +
          std::to_string(artwork.getHeight()) + " /ColorSpace /DeviceRGB /BitsPerComponent 8 /Interpolate false" +
          " /Length " + std::to_string(samples.size()) + " >>\nstream\n" + samples + "\nendstream",
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>",
      "<< /Length " + std::to_string(content.size()) + " >>\nstream\n" + content + "endstream"};
  // The binary comment line tells transfer programs the file is binary (PDF 32000, 7.5.2).
  std::string pdf = "%PDF-1.6\n%\xe2\xe3\xcf\xd3\n";
  std::vector<std::size_t> offsets;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(k + 1) + " 0 obj\n" + objects[k] + "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (const std::size_t offset : offsets) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", offset);
    pdf += entry;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R >>\nstartxref\n" +
         std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

}  // namespace vservo
