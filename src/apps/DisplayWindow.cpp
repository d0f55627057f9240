// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/DisplayWindow.h"

#include <cstdlib>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpException.h>
#include <visp3/gui/vpDisplayOpenCV.h>
#include <visp3/gui/vpDisplayX.h>

#if defined(VISP_HAVE_X11)
#include <X11/Xlib.h>
#include <unistd.h>
#endif

namespace vservo::cli {
namespace {

std::string environment(const char *name)
{
  const char *value = std::getenv(name);
  return value ? value : "";
}

#if defined(VISP_HAVE_X11)
void write_line(const std::string &text)
{
  const std::string line = text + "\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
}

// Xlib's default handlers print several lines and exit() from inside the library (a window
// size the server refuses ends in a crash in atexit handlers). These print vservo's one line
// and end the process at once: nothing has been committed, so the earlier output stays.
int on_x_error(Display *display, XErrorEvent *event)
{
  char text[256] = {};
  XGetErrorText(display, event->error_code, text, sizeof text);
  write_line("vservo: --display: the X server refused the window (" + std::string(text) + ", request " +
             std::to_string(static_cast<int>(event->request_code)) + "); run without --display");
  std::_Exit(1);
}

int on_x_io_error(Display *)
{
  write_line("vservo: --display: the connection to the X server was lost; run without --display");
  std::_Exit(1);
}
#endif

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
    XSetErrorHandler(on_x_error);
    XSetIOErrorHandler(on_x_io_error);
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
