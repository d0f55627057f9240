// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Images between NumPy and OpenCV: the HxWx3 uint8 BGR arrays of OpenCV's Python bindings (or
// HxW grey) seen as a cv::Mat without a copy, and rendered views handed back as arrays.

#include <pybind11/numpy.h>

#include <opencv2/core.hpp>

namespace vservo::python {

/// A view of `array` (it must stay alive and unchanged while the Mat is used). Throws
/// std::invalid_argument (Python's ValueError) naming what is wrong: not uint8, not HxWx3 or HxW,
/// not C-contiguous, empty.
cv::Mat image_view(const pybind11::array &array);

/// A copy of an 8-bit image (BGR or grey) as an HxWx3 or HxW uint8 array.
pybind11::array_t<std::uint8_t> image_array(const cv::Mat &image);

}  // namespace vservo::python
