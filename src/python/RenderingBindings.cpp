// SPDX-License-Identifier: GPL-2.0-or-later
// vservo.render: the simulated camera's view of a marker, for synthetic experiments in Python.

#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "NumpyImage.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/features/MarkerPlate.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/SceneRenderer.h>

namespace py = pybind11;

namespace vservo::python {
namespace {

vpHomogeneousMatrix pose_of(const py::array_t<double, py::array::c_style | py::array::forcecast> &matrix)
{
  if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4)
    throw std::invalid_argument("camera_T_marker: expected a 4x4 homogeneous matrix");
  vpHomogeneousMatrix pose;
  const auto cells = matrix.unchecked<2>();
  for (unsigned int r = 0; r < 4; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      pose[r][c] = cells(r, c);
  if (!pose.isAnHomogeneousMatrix(1e-6))
    throw std::invalid_argument("camera_T_marker: not a rigid transform (its rotation must be orthonormal with "
                                "determinant 1 and its last row 0 0 0 1, to 1e-6)");
  return pose;
}

}  // namespace

void bind_rendering(py::module_ &module)
{
  module.def(
      "render",
      [](const std::string &marker, const py::array_t<double, py::array::c_style | py::array::forcecast> &camera_T_marker,
         const std::optional<std::string> &texture) {
        const vpHomogeneousMatrix pose = pose_of(camera_T_marker);
        const MarkerArtwork artwork = make_marker_artwork(parse_marker_kind(marker), texture.value_or(""));
        cv::Mat view;
        {
          const py::gil_scoped_release unlocked;
          SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
          view = renderer.render_bgr(vpHomogeneousMatrix(), pose);
        }
        return image_array(view);
      },
      py::arg("marker"), py::arg("camera_T_marker"), py::arg("texture") = py::none(),
      "The default camera's view (1024x768, f 823 px) of `marker`'s 0.25 m plate at camera_T_marker (4x4, metres; "
      "the marker frame in the camera frame, z along the optical axis) over the default background, as an "
      "HxWx3 uint8 BGR array. texture: another artwork image for the plate.");

  module.def(
      "reference_points",
      [](const std::string &marker, const std::optional<std::string> &texture) {
        const MarkerArtwork artwork = make_marker_artwork(parse_marker_kind(marker), texture.value_or(""));
        const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
        py::array_t<double> out({py::ssize_t{4}, py::ssize_t{3}});
        auto cells = out.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < 4; ++i) {
          const vpColVector p = plate_point(plate, artwork.reference_points.at(static_cast<std::size_t>(i)));
          for (py::ssize_t k = 0; k < 3; ++k)
            cells(i, k) = p[static_cast<unsigned int>(k)];
        }
        return out;
      },
      py::arg("marker"), py::arg("texture") = py::none(),
      "The marker's four reference points p1..p4 in its plate frame (4x3, metres, z = 0; the plate's +z faces "
      "the camera that reads it), where render() draws them: their projection is where detect() should find them.");
}

}  // namespace vservo::python
