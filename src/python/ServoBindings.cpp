// SPDX-License-Identifier: GPL-2.0-or-later
// vservo._servo: the closed loop of `vservo servo` on a command line of its options, read and
// run by the command's own code (apps/ServoRequest.h, apps/ServoScene.h) so that the same
// options give the same steps; the GIL is released while the loop runs.
// vservo/__init__.py's servo() turns keyword arguments into that command line.

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "apps/PlotScripts.h"
#include "apps/ServoRequest.h"
#include "apps/ServoScene.h"
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/LogColumns.h>

namespace py = pybind11;

namespace vservo::python {
namespace {

// A CSV cell's number: steps.csv leaves a non-finite value's cell empty, Python reads NaN.
double cell(double value) { return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN(); }

// One step's cells by steps.csv's column names.
std::map<std::string, double> step_cells(const LoopStep &s)
{
  std::map<std::string, double> cells{{"step", s.step},
                                      {"t", s.t},
                                      {"found", s.found ? 1 : 0},
                                      {"detect_ms", s.detect_ms},
                                      {"err_max_px", cell(s.err_max_px)},
                                      {"det_err_max_px", cell(s.det_err_max_px)},
                                      {"tau_ms", s.tau_ms},
                                      {"unpainted_px", s.unpainted_px}};
  for (std::size_t j = 0; j < s.q_at_image.size(); ++j) {
    cells["q" + std::to_string(j + 1)] = cell(s.q_at_image[j]);
    cells["qd" + std::to_string(j + 1)] = cell(s.qd[j]);
  }
  const char *twist[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (std::size_t k = 0; k < s.camera_twist.size(); ++k)
    cells[twist[k]] = s.camera_twist[k];
  return cells;
}

// The value of `name` in `values`; a column without one is this binding's defect.
template <typename Value>
const Value &column_value(const std::map<std::string, Value> &values, const std::string &name)
{
  const auto it = values.find(name);
  if (it == values.end())
    throw std::logic_error("vservo.servo: no value for the column " + name + " (src/python/ServoBindings.cpp)");
  return it->second;
}

// steps.csv's column names and an N x columns float64 table of the steps.
std::pair<std::vector<std::string>, py::array_t<double>> step_table(const std::vector<LoopStep> &steps)
{
  std::vector<std::string> names;
  for (const CsvColumn &column : servo_step_columns())
    names.push_back(column.name);
  py::array_t<double> table({static_cast<py::ssize_t>(steps.size()), static_cast<py::ssize_t>(names.size())});
  auto cells = table.mutable_unchecked<2>();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::map<std::string, double> values = step_cells(steps[i]);
    for (std::size_t c = 0; c < names.size(); ++c)
      cells(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(c)) = column_value(values, names[c]);
  }
  return {names, table};
}

// summary.csv's and limits.csv's columns by name, as Python values.
py::dict summary_dict(const LoopSummary &s)
{
  const std::map<std::string, py::object> values{
      {"marker", py::str(s.marker)},
      {"motion", py::str(s.motion)},
      {"dt", py::float_(s.dt)},
      {"tau", py::float_(s.tau)},
      {"predict", py::str(s.predict)},
      {"points", py::int_(s.points)},
      {"max_err_px", py::float_(cell(s.max_err_px))},
      {"rms_err_px", py::float_(cell(s.rms_err_px))},
      {"lost_frames", py::int_(s.lost_frames)},
      {"tracked", py::bool_(s.tracked)},
      {"robot", py::str(s.robot)},
      {"rms_err_px_after5", py::float_(cell(s.rms_err_px_after_settling))},
      {"joint_limit_avoidance", py::str(s.joint_limit_avoidance ? "on" : "off")},
      {"min_joint_margin", py::float_(s.min_joint_margin)},
      {"min_margin_joint", py::int_(s.min_margin_joint)},
      {"max_velocity_ratio", py::float_(s.max_velocity_ratio)},
      {"mean_detect_ms", py::float_(s.mean_detect_ms)}};
  py::dict summary;
  for (const CsvColumns &columns : {servo_summary_columns(), servo_limits_columns()})
    for (const CsvColumn &column : columns)
      summary[py::str(column.name)] = column_value(values, column.name);
  return summary;
}

// Runs `vservo servo` with `args` (--out optional), writing the command's files when --out is given.
LoopRun run_servo_arguments(const std::vector<std::string> &args)
{
  cli::CommandLine cl = cli::servo_command_line(cli::OutOption::optional);
  if (!cl.parse(args))
    throw cli::UsageError("servo: --help is the command's (vservo servo --help); help(vservo.servo) is Python's");
  const cli::ServoRequest request = cli::servo_request_from(cl);
  if (request.display || !request.video.empty())
    throw cli::UsageError("servo: --display and --video are the command's (vservo servo): vservo.servo runs "
                          "without a window or a video");
  std::optional<OutputDirectory> out;
  if (!request.out.empty())
    out.emplace(request.out, "vservo servo", servo_output_kinds());
  cli::ServoScene scene(request);
  const LoopRun run = scene.run();
  if (out) {
    scene.write(*out, run);
    cli::run_plot_script("plot_servo.py", {out->file("steps.csv").string(), out->file("joint_limits.csv").string(),
                                           out->staging().string()});
    out->commit();
  }
  return run;
}

}  // namespace

void bind_servo(py::module_ &module)
{
  py::register_local_exception_translator([](std::exception_ptr error) {
    try {
      if (error)
        std::rethrow_exception(error);
    } catch (const cli::UsageError &e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  module.def(
      "_servo",
      [](const std::vector<std::string> &args) {
        LoopRun run;
        {
          const py::gil_scoped_release unlocked;
          run = run_servo_arguments(args);
        }
        auto [names, table] = step_table(run.steps);
        return py::make_tuple(names, table, summary_dict(run.summary));
      },
      py::arg("args"),
      "Runs `vservo servo ARGS` (--out optional) and returns (steps.csv's column names, the steps as an N x "
      "columns float64 array, the summary as a dict). vservo.servo() is the keyword-argument front end.");
}

}  // namespace vservo::python
