// SPDX-License-Identifier: GPL-2.0-or-later
// The compiled part of the Python package `vservo` (vservo/__init__.py re-exports it).

#include "Bindings.h"

PYBIND11_MODULE(_vservo, module)
{
  module.doc() = "vservo's detectors, PA10 model, renderer and closed loop (the compiled part).";
  vservo::python::bind_detection(module);
  vservo::python::bind_robot(module);
  vservo::python::bind_rendering(module);
  vservo::python::bind_servo(module);
}
