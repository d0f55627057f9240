// SPDX-License-Identifier: GPL-2.0-or-later
// vservo.detect and vservo.Detector: the marker detectors on NumPy images, with the GIL
// released while they work so that threads detect at once.

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "NumpyImage.h"
#include "apps/ShareDirectory.h"
#include <vservo/features/DetectorFactory.h>

namespace py = pybind11;

namespace vservo::python {
namespace {

// One detector's answer for Python: the points as arrays, the time it took.
struct Detection {
  MarkerDetection result;
  double ms = 0;

  py::array_t<double> points() const
  {
    py::array_t<double> out({static_cast<py::ssize_t>(result.points.size()), py::ssize_t{2}});
    auto cells = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < result.points.size(); ++i) {
      cells(static_cast<py::ssize_t>(i), 0) = result.points[i].get_u();
      cells(static_cast<py::ssize_t>(i), 1) = result.points[i].get_v();
    }
    return out;
  }
  py::object center() const
  {
    if (!result.found)
      return py::none();
    py::array_t<double> out(2);
    out.mutable_at(0) = result.center.get_u();
    out.mutable_at(1) = result.center.get_v();
    return std::move(out);
  }
  std::string repr() const
  {
    if (!result.found)
      return "Detection(found=False, ms=" + std::to_string(ms) + ")";
    std::string text = "Detection(found=True, points=[";
    for (std::size_t i = 0; i < result.points.size(); ++i)
      text += (i ? ", " : "") + std::string("(") + std::to_string(result.points[i].get_u()) + ", " +
              std::to_string(result.points[i].get_v()) + ")";
    return text + "], ms=" + std::to_string(ms) + ")";
  }
};

// A detector with the last answer it found, for tracking mode.
class Detector {
public:
  Detector(const std::string &marker, const std::optional<std::string> &config, const std::optional<std::string> &reference)
      : detector_(make(marker, config, reference))
  {
  }

  Detection detect(const py::array &image) { return run(image, false); }
  Detection track(const py::array &image) { return run(image, true); }
  void reset() { previous_ = MarkerDetection::not_found(); }
  std::string marker() const { return detector_->name(); }

private:
  static std::unique_ptr<MarkerDetector> make(const std::string &marker, const std::optional<std::string> &config,
                                              const std::optional<std::string> &reference)
  {
    ParameterOverrides overrides;
    if (reference)
      overrides["reference"] = *reference;
    const std::string config_path =
        config ? cli::data_file_argument(*config, "config", ".yml", "config").string() : std::string();
    return make_detector(marker, config_path, overrides);
  }

  Detection run(const py::array &image, bool tracking)
  {
    const cv::Mat view = image_view(image);
    Detection out;
    {
      const py::gil_scoped_release unlocked;
      const auto start = std::chrono::steady_clock::now();
      out.result = tracking && previous_.found ? detector_->track(view, previous_) : detector_->detect(view);
      out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    previous_ = out.result.found ? out.result : MarkerDetection::not_found();
    return out;
  }

  std::unique_ptr<MarkerDetector> detector_;
  MarkerDetection previous_;
};

}  // namespace

void bind_detection(py::module_ &module)
{
  py::class_<Detection>(module, "Detection", "One detector's answer for one image.")
      .def_property_readonly(
          "found", [](const Detection &d) { return d.result.found; }, "whether the marker was found")
      .def_property_readonly("points", &Detection::points,
                             "Nx2 float64 array of the reference points (u, v) in pixels, in the order of the "
                             "detect CSV (p1..p4; 0x2 when not found); (0, 0) is the top-left pixel's centre")
      .def_property_readonly("center", &Detection::center, "the marker centre (u, v), or None when not found")
      .def_property_readonly(
          "ms", [](const Detection &d) { return d.ms; }, "the detector's wall time on this image, milliseconds")
      .def("__repr__", &Detection::repr);

  py::class_<Detector>(module, "Detector",
                       "A marker detector that keeps its last answer: track() searches around it first, as "
                       "`vservo detect --track` does.")
      .def(py::init<const std::string &, const std::optional<std::string> &, const std::optional<std::string> &>(),
           py::arg("marker") = "color", py::arg("config") = py::none(), py::arg("reference") = py::none(),
           "marker: color, thinline, thickline, texture or apriltag. config: a detector YAML file or a shipped "
           "config's name (as `vservo detect --config`). reference: the texture marker's artwork image.")
      .def("detect", &Detector::detect, py::arg("image"),
           "Searches the whole HxWx3 uint8 BGR (or HxW grey) image; returns a Detection.")
      .def("track", &Detector::track, py::arg("image"),
           "Tracking mode: around the last found marker first, the whole image otherwise.")
      .def("reset", &Detector::reset, "Forgets the last answer (the next track() searches the whole image).")
      .def_property_readonly("marker", &Detector::marker, "the marker's name");

  module.def(
      "detect",
      [](const py::array &image, const std::string &marker, const std::optional<std::string> &config,
         const std::optional<std::string> &reference) { return Detector(marker, config, reference).detect(image); },
      py::arg("image"), py::arg("marker") = "color", py::arg("config") = py::none(), py::arg("reference") = py::none(),
      "Detects `marker` in an HxWx3 uint8 BGR image (as cv2.imread gives it) and returns a Detection with .found, "
      ".points (4x2 float64), .center and .ms. Errors raise ValueError or RuntimeError with the CLI's messages.");
}

}  // namespace vservo::python
