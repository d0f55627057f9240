// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Opening a ViSP window for `--display`: vpDisplayX, with vpDisplayOpenCV (highgui, which
// also reaches a Wayland session) as the fallback.

#include <memory>
#include <string>

#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo::cli {

/// A window showing `image` (scaled down to fit the screen when larger). Throws
/// std::runtime_error, one line saying which displays were tried and why none opened, when
/// there is no display (DISPLAY and WAYLAND_DISPLAY unset) or none accepts a window.
std::unique_ptr<vpDisplay> open_display_window(vpImage<vpRGBa> &image, const std::string &title);

/// What the window of `display` shows of `image`, overlay included (vpDisplay::getImage);
/// empty when no window is open (`display` null).
vpImage<vpRGBa> window_contents(const vpImage<vpRGBa> &image, const vpDisplay *display);

}  // namespace vservo::cli
