// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A marker's artwork as a PDF page that prints at true size: the plate measures 250 mm when
// printed at 100 % (no fit-to-page), on A3 paper (250 mm does not fit across A4 or Letter).

#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

/// The page: A3 portrait.
constexpr double kPrintPageWidthMm = 297.0;
constexpr double kPrintPageHeightMm = 420.0;

/// The bytes of a one-page PDF 1.6: `artwork` stretched over a `side_mm` square centred on the
/// page (one image sample per artwork pixel, uncompressed RGB, not interpolated), a thin grey
/// cutting frame 1 mm outside it, a 100 mm ruler to check the printer's scale, and `caption`
/// (ASCII) under it. The viewer preference PrintScaling /None asks print dialogs for 100 %.
std::string printable_marker_pdf(const vpImage<vpRGBa> &artwork, double side_mm, const std::string &caption);

}  // namespace vservo
