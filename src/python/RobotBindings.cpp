// SPDX-License-Identifier: GPL-2.0-or-later
// vservo.Pa10: the arm's forward kinematics, tool Jacobian and limits for NumPy.

#include <array>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>

namespace py = pybind11;

namespace vservo::python {
namespace {

JointVector joints(const std::vector<double> &q)
{
  if (q.size() != kPa10Joints)
    throw std::invalid_argument("Pa10: expected " + std::to_string(kPa10Joints) + " joint angles in radians, got " +
                                std::to_string(q.size()));
  JointVector out{};
  std::copy(q.begin(), q.end(), out.begin());
  return out;
}

template <class Matrix>
py::array_t<double> array_of(const Matrix &m)
{
  py::array_t<double> out({static_cast<py::ssize_t>(m.getRows()), static_cast<py::ssize_t>(m.getCols())});
  auto cells = out.mutable_unchecked<2>();
  for (unsigned int r = 0; r < m.getRows(); ++r)
    for (unsigned int c = 0; c < m.getCols(); ++c)
      cells(r, c) = m[r][c];
  return out;
}

py::array_t<double> vector_of(const vpColVector &v)
{
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  for (unsigned int i = 0; i < v.size(); ++i)
    out.mutable_at(i) = v[i];
  return out;
}

}  // namespace

void bind_robot(py::module_ &module)
{
  py::class_<Pa10Model>(module, "Pa10", "The Mitsubishi PA10 carrying the camera: DH model, camera mount and limits.")
      .def(py::init(&make_pa10_model))
      .def(
          "fk", [](const Pa10Model &model, const std::vector<double> &q) { return array_of(world_T_camera(model, joints(q))); },
          py::arg("q"), "The camera frame in world (4x4) at the seven joint angles q (radians), as `vservo fk`.")
      .def(
          "tool", [](const Pa10Model &model, const std::vector<double> &q) { return array_of(world_T_tool(model, joints(q))); },
          py::arg("q"), "The tool frame in world (4x4) at q.")
      .def(
          "eJe",
          [](const Pa10Model &model, const std::vector<double> &q) {
            return array_of(tool_jacobian_tool(forward_kinematics(model, joints(q))));
          },
          py::arg("q"), "The tool's 6x7 Jacobian in the tool frame (v, w) at q, as vpServo's eJe.")
      .def_property_readonly(
          "limits",
          [](const Pa10Model &model) {
            py::dict limits;
            limits["position_min"] = vector_of(model.limits.position_min);
            limits["position_max"] = vector_of(model.limits.position_max);
            limits["velocity_max"] = vector_of(model.limits.velocity_max);
            return limits;
          },
          "dict of 7-vectors: position_min, position_max (rad) and velocity_max (rad/s)")
      .def_property_readonly_static(
          "start", [](const py::object &) {
            const JointVector q = pa10_start_configuration();
            return std::vector<double>(q.begin(), q.end());
          },
          "the start configuration q0 (radians)");
}

}  // namespace vservo::python
