// SPDX-License-Identifier: GPL-2.0-or-later
#include "NumpyImage.h"

#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace vservo::python {

cv::Mat image_view(const py::array &array)
{
  if (!array.dtype().is(py::dtype::of<std::uint8_t>()))
    throw std::invalid_argument("image: expected a uint8 array (8-bit BGR as cv2.imread gives it), got dtype " +
                                std::string(py::str(array.dtype())));
  const bool colour = array.ndim() == 3 && array.shape(2) == 3;
  if (!colour && array.ndim() != 2) {
    std::string shape;
    for (py::ssize_t i = 0; i < array.ndim(); ++i)
      shape += (i ? "x" : "") + std::to_string(array.shape(i));
    throw std::invalid_argument("image: expected an HxWx3 (BGR) or HxW (grey) array, got shape " +
                                (shape.empty() ? std::string("()") : shape));
  }
  if (!(array.flags() & py::array::c_style))
    throw std::invalid_argument("image: the array is not C-contiguous (a slice or a transpose?): pass "
                                "numpy.ascontiguousarray(image)");
  if (array.shape(0) == 0 || array.shape(1) == 0)
    throw std::invalid_argument("image: the array is empty (" + std::to_string(array.shape(0)) + "x" +
                                std::to_string(array.shape(1)) + ")");
  // The detectors only read it: the cast keeps the caller's buffer, without a copy.
  return cv::Mat(static_cast<int>(array.shape(0)), static_cast<int>(array.shape(1)), colour ? CV_8UC3 : CV_8UC1,
                 const_cast<void *>(array.data()));
}

py::array_t<std::uint8_t> image_array(const cv::Mat &image)
{
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::logic_error("image_array: expected an 8-bit grey or BGR image");
  const cv::Mat dense = image.isContinuous() ? image : image.clone();
  std::vector<py::ssize_t> shape{dense.rows, dense.cols};
  if (dense.channels() == 3)
    shape.push_back(3);
  py::array_t<std::uint8_t> out(shape);
  std::copy(dense.datastart, dense.dataend, out.mutable_data());
  return out;
}

}  // namespace vservo::python
