// Pieces of the extension module manipopt._manipopt, one Bind* per file.
#pragma once

#include <memory>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt::python {

namespace py = pybind11;

/// A robot shared by the Python objects (problems, results) that use it.
struct RobotHandle {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const RobotGeometry> geometry;  ///< its collision bodies
};

/// A copy of v as a (size,) float64 array.
inline py::array_t<double> ToArray(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  Eigen::Map<Eigen::VectorXd>(out.mutable_data(), v.size()) = v;
  return out;
}

/// A str or os.PathLike argument as a path string; manipopt::Error (key `name`) otherwise.
std::string PathArgument(const py::handle& value, const std::string& name);

/// A str argument; manipopt::Error (key `name`) otherwise.
std::string TextArgument(const py::handle& value, const std::string& name);

void BindRobot(py::module_& m);
void BindPlanning(py::module_& m);
void BindBench(py::module_& m);

}  // namespace manipopt::python
