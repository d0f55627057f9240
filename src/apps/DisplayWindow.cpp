#include "apps/DisplayWindow.h"

#include <cstdlib>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpException.h>
#include <visp3/gui/vpDisplayOpenCV.h>
#include <visp3/gui/vpDisplayX.h>

namespace vservo::cli {
namespace {

std::string environment(const char *name)
{
  const char *value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

std::unique_ptr<vpDisplay> open_display_window(vpImage<vpRGBa> &image, const std::string &title)
{
  const std::string x11 = environment("DISPLAY");
  const std::string wayland = environment("WAYLAND_DISPLAY");
  if (x11.empty() && wayland.empty())
    throw std::runtime_error("--display: no display to open a window on (DISPLAY and WAYLAND_DISPLAY are not set; "
                             "run from a desktop session, over ssh -X, or under Xvfb)");
  std::string tried;
#if defined(VISP_HAVE_X11)
  if (!x11.empty()) {
    try {
      return std::make_unique<vpDisplayX>(image, -1, -1, title, vpDisplay::SCALE_AUTO);
    } catch (const vpException &e) {
      tried = "vpDisplayX on DISPLAY=" + x11 + ": " + e.getStringMessage();
    }
  }
#endif
#if defined(VISP_HAVE_OPENCV)
  // After vpDisplayX failed on the same X display, highgui would fail there too (with GTK
  // warnings of its own); it is tried for Wayland, or when ViSP has no X11 display.
  if (!wayland.empty() || tried.empty()) {
    try {
      return std::make_unique<vpDisplayOpenCV>(image, -1, -1, title, vpDisplay::SCALE_AUTO);
    } catch (const vpException &e) {
      tried += (tried.empty() ? "" : "; ") + std::string("vpDisplayOpenCV: ") + e.getStringMessage();
    } catch (const cv::Exception &e) {
      tried += (tried.empty() ? "" : "; ") + std::string("vpDisplayOpenCV: ") + e.err;
    }
  }
#endif
  if (tried.empty())
    tried = "this ViSP has neither vpDisplayX nor vpDisplayOpenCV";
  throw std::runtime_error("--display: cannot open a window (" + tried + ")");
}

vpImage<vpRGBa> window_contents(const vpImage<vpRGBa> &image, const vpDisplay *display)
{
  vpImage<vpRGBa> shown;
  if (display)
    vpDisplay::getImage(image, shown);
  return shown;
}

}  // namespace vservo::cli
