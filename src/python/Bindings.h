// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The parts of the Python module `vservo._vservo`, one function per concern, each adding its
// functions and classes to the module.

#include <pybind11/pybind11.h>

namespace vservo::python {

void bind_detection(pybind11::module_ &module);
void bind_robot(pybind11::module_ &module);
void bind_rendering(pybind11::module_ &module);
void bind_servo(pybind11::module_ &module);

}  // namespace vservo::python
