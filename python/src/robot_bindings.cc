// manipopt.Robot: a URDF chain and its kinematics. Every kinematics method takes one
// configuration (n,) or a batch (N, n) and returns the matching shape; a batch runs in C++ with
// one workspace and the GIL released.
#include <sstream>
#include <string>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inspection.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/io/inspection_json.h>

#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"

namespace manipopt::python {
namespace {

ManipulabilityRows ParseRows(const std::string& text) {
  ManipulabilityRows rows;
  if (!ParseManipulabilityRows(text, &rows)) {
    throw Error("must be all, translational or rotational, got '" + text + "'", "", "rows");
  }
  return rows;
}

// Runs `each(q, data, i)` on every configuration with one workspace, without the GIL.
template <typename Each>
void ForEachConfiguration(const RobotModel& model, const ConfigurationArray& q, Each each) {
  py::gil_scoped_release release;
  KinematicsData data(model);
  const int n = model.num_joints();
  for (py::ssize_t i = 0; i < q.count; ++i) {
    ComputeForwardKinematics(model, Eigen::Map<const Eigen::VectorXd>(q.row(i), n), &data);
    each(data, i);
  }
}

// (N, rest...) for a batch, (rest...) for one configuration.
py::array_t<double> Output(const ConfigurationArray& q, std::vector<py::ssize_t> rest) {
  if (q.batch) rest.insert(rest.begin(), q.count);
  return py::array_t<double>(rest);
}

py::object ScalarOrArray(const ConfigurationArray& q, py::array_t<double> values) {
  if (q.batch) return std::move(values);
  return py::float_(values.data()[0]);
}

py::array_t<double> Fk(const RobotModel& model, const py::handle& value) {
  const ConfigurationArray q = CheckConfigurations(value, model.num_joints(), "q");
  py::array_t<double> out = Output(q, {4, 4});
  double* poses = out.mutable_data();
  ForEachConfiguration(model, q, [&](const KinematicsData& data, py::ssize_t i) {
    // Row-major 4×4 homogeneous transform.
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(poses + 16 * i) =
        data.tip_pose.matrix();
  });
  return out;
}

py::array_t<double> JacobianOf(const RobotModel& model, const py::handle& value) {
  const int n = model.num_joints();
  const ConfigurationArray q = CheckConfigurations(value, n, "q");
  py::array_t<double> out = Output(q, {6, n});
  double* jacobians = out.mutable_data();
  ForEachConfiguration(model, q, [&](const KinematicsData& data, py::ssize_t i) {
    Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(jacobians + 6 * n * i, 6,
                                                                          n) = data.jacobian;
  });
  return out;
}

py::object ManipulabilityOf(const RobotModel& model, const py::handle& value,
                            const std::string& rows_text) {
  const ManipulabilityRows rows = ParseRows(rows_text);
  const ConfigurationArray q = CheckConfigurations(value, model.num_joints(), "q");
  py::array_t<double> out = Output(q, {});
  double* m = out.mutable_data();
  ForEachConfiguration(model, q, [&](const KinematicsData& data, py::ssize_t i) {
    m[i] = Manipulability(data.jacobian, rows);
  });
  return ScalarOrArray(q, out);
}

py::array_t<double> GradientOf(const RobotModel& model, const py::handle& value,
                               const std::string& rows_text) {
  const ManipulabilityRows rows = ParseRows(rows_text);
  const int n = model.num_joints();
  const ConfigurationArray q = CheckConfigurations(value, n, "q");
  py::array_t<double> out = Output(q, {n});
  double* gradients = out.mutable_data();
  JointVector gradient(n);
  ForEachConfiguration(model, q, [&](const KinematicsData& data, py::ssize_t i) {
    ManipulabilityWithGradient(data, rows, &gradient);
    Eigen::Map<Eigen::VectorXd>(gradients + n * i, n) = gradient;
  });
  return out;
}

py::array_t<double> SingularValuesOf(const RobotModel& model, const py::handle& value,
                                     const std::string& rows_text) {
  const ManipulabilityRows rows = ParseRows(rows_text);
  const int n = model.num_joints();
  const ConfigurationArray q = CheckConfigurations(value, n, "q");
  const int block = rows == ManipulabilityRows::kAll ? 6 : 3;
  const int k = std::min(block, n);
  py::array_t<double> out = Output(q, {k});
  double* values = out.mutable_data();
  ForEachConfiguration(model, q, [&](const KinematicsData& data, py::ssize_t i) {
    Eigen::Map<Eigen::VectorXd>(values + k * i, k) = ComputeSingularValues(data.jacobian, rows);
  });
  return out;
}

py::object InspectOne(const RobotModel& model, const Eigen::VectorXd& q) {
  std::ostringstream json;
  WriteInspectionJson(Inspect(model, q), model, nullptr, json);
  return py::module_::import("json").attr("loads")(json.str());
}

py::object InspectOf(const RobotModel& model, const py::handle& value) {
  const int n = model.num_joints();
  const ConfigurationArray q = CheckConfigurations(value, n, "q");
  if (!q.batch) return InspectOne(model, Eigen::Map<const Eigen::VectorXd>(q.row(0), n));
  py::list out;
  for (py::ssize_t i = 0; i < q.count; ++i) {
    out.append(InspectOne(model, Eigen::Map<const Eigen::VectorXd>(q.row(i), n)));
  }
  return std::move(out);
}

py::object WithinLimits(const RobotModel& model, const py::handle& value) {
  const int n = model.num_joints();
  const ConfigurationArray q = CheckConfigurations(value, n, "q");
  if (!q.batch)
    return py::bool_(model.WithinLimits(Eigen::Map<const Eigen::VectorXd>(q.row(0), n)));
  py::array_t<bool> out(q.count);
  for (py::ssize_t i = 0; i < q.count; ++i) {
    out.mutable_data()[i] = model.WithinLimits(Eigen::Map<const Eigen::VectorXd>(q.row(i), n));
  }
  return std::move(out);
}

py::list CollisionBodies(const RobotModel& model, const RobotGeometry& geometry) {
  py::list out;
  for (const RobotBody& body : BodiesFromUrdf(model, geometry)) {
    const Shape& shape = body.geometry.shape;
    const Eigen::Quaterniond rotation(body.origin.linear());
    py::dict entry;
    entry["link"] = model.links()[body.link].name;
    entry["name"] = body.name;
    entry["shape"] = std::string(ToString(shape.kind));
    entry["radius"] = shape.radius;
    entry["length"] = shape.length;
    entry["position"] = ToArray(Eigen::VectorXd(body.origin.translation()));
    entry["quaternion_xyzw"] = ToArray(Eigen::VectorXd(rotation.coeffs()));
    out.append(entry);
  }
  return out;
}

py::array_t<double> JointValues(const RobotModel& model, double Joint::*member) {
  Eigen::VectorXd values(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) values[j] = model.joints()[j].*member;
  return ToArray(values);
}

}  // namespace

void BindRobot(py::module_& m) {
  py::class_<RobotHandle>(m, "Robot", R"doc(
A serial chain from a URDF: its joints, limits, kinematics and collision bodies.

Kinematics follow the CLI (``manipopt inspect``): the Jacobian is 6×n with rows [v; ω] in the
base frame at the tip origin; manipulability is Yoshikawa's √det(J Jᵀ) of the selected rows
("all", "translational" or "rotational"). Every kinematics method takes one configuration of
shape (n,) or a batch of shape (N, n) (float64, C-contiguous, finite) and returns the matching
shape; a batch runs in C++ without per-configuration Python overhead.
)doc")
      .def_static(
          "from_urdf",
          [](const py::object& path, const py::object& base, const py::object& tip,
             const std::vector<std::string>& package_paths) {
            const std::string urdf = PathArgument(path, "path");
            auto model = std::make_shared<const RobotModel>(
                RobotModel::FromUrdfFile(urdf, base.is_none() ? "" : TextArgument(base, "base"),
                                         tip.is_none() ? "" : TextArgument(tip, "tip")));
            GeometryOptions options;
            options.packages.package_paths = package_paths;
            auto geometry = std::make_shared<const RobotGeometry>(
                RobotGeometry::FromUrdfFile(*model, urdf, options));
            return RobotHandle{std::move(model), std::move(geometry)};
          },
          py::arg("path"), py::arg("base") = py::none(), py::arg("tip") = py::none(),
          py::arg("package_paths") = std::vector<std::string>{},
          R"doc(Loads the chain from ``base`` (default: the URDF's root) to ``tip`` (default: its
single leaf). ``package_paths`` are searched first for ``package://`` meshes, then
ROS_PACKAGE_PATH and AMENT_PREFIX_PATH. Raises manipopt.Error naming the file and line.)doc")
      .def_property_readonly(
          "name", [](const RobotHandle& r) { return r.model->name(); }, "The URDF's robot name.")
      .def_property_readonly(
          "dof", [](const RobotHandle& r) { return r.model->num_joints(); },
          "Number of moving joints n.")
      .def_property_readonly(
          "joint_names", [](const RobotHandle& r) { return r.model->joint_names(); },
          "Moving joints from base to tip.")
      .def_property_readonly(
          "base_link", [](const RobotHandle& r) { return r.model->base_link(); }, "Base link.")
      .def_property_readonly(
          "tip_link", [](const RobotHandle& r) { return r.model->tip_link(); }, "Tip link.")
      .def_property_readonly(
          "lower", [](const RobotHandle& r) { return JointValues(*r.model, &Joint::lower); },
          "Lower position limits (n,), -inf for continuous joints.")
      .def_property_readonly(
          "upper", [](const RobotHandle& r) { return JointValues(*r.model, &Joint::upper); },
          "Upper position limits (n,), +inf for continuous joints.")
      .def_property_readonly(
          "limits",
          [](const RobotHandle& r) {
            return py::make_tuple(JointValues(*r.model, &Joint::lower),
                                  JointValues(*r.model, &Joint::upper));
          },
          "(lower, upper) position limits, each (n,).")
      .def_property_readonly(
          "velocity_limits",
          [](const RobotHandle& r) { return JointValues(*r.model, &Joint::max_velocity); },
          "Speed limits (n,) [rad/s or m/s], +inf where the URDF gives none.")
      .def(
          "fk", [](const RobotHandle& r, const py::handle& q) { return Fk(*r.model, q); },
          py::arg("q"), "Tip pose in the base frame: (4, 4), or (N, 4, 4) for a batch.")
      .def(
          "jacobian",
          [](const RobotHandle& r, const py::handle& q) { return JacobianOf(*r.model, q); },
          py::arg("q"), "Geometric Jacobian [v; ω] at the tip: (6, n), or (N, 6, n).")
      .def(
          "manipulability",
          [](const RobotHandle& r, const py::handle& q, const std::string& rows) {
            return ManipulabilityOf(*r.model, q, rows);
          },
          py::arg("q"), py::arg("rows") = "all",
          "Yoshikawa index of the selected rows of J: a float, or (N,) for a batch.")
      .def(
          "manipulability_gradient",
          [](const RobotHandle& r, const py::handle& q, const std::string& rows) {
            return GradientOf(*r.model, q, rows);
          },
          py::arg("q"), py::arg("rows") = "all",
          "∂m/∂q, analytic and finite at singularities: (n,), or (N, n).")
      .def(
          "singular_values",
          [](const RobotHandle& r, const py::handle& q, const std::string& rows) {
            return SingularValuesOf(*r.model, q, rows);
          },
          py::arg("q"), py::arg("rows") = "all",
          "Singular values of the selected rows of J, descending: (k,), or (N, k).")
      .def(
          "within_limits",
          [](const RobotHandle& r, const py::handle& q) { return WithinLimits(*r.model, q); },
          py::arg("q"), "Whether q is within the position limits: a bool, or (N,) bools.")
      .def(
          "inspect",
          [](const RobotHandle& r, const py::handle& q) { return InspectOf(*r.model, q); },
          py::arg("q"),
          "Everything ``manipopt inspect --json`` prints for q, as a dict (a list for a batch).")
      .def_property_readonly(
          "collision_bodies",
          [](const RobotHandle& r) { return CollisionBodies(*r.model, *r.geometry); },
          R"doc(The planning bodies from the URDF's <collision> elements (meshes get fitted
spheres and capsules): dicts with link, name, shape (sphere|capsule), radius, length, position
and quaternion_xyzw in the link frame, a capsule's core along its local z.)doc")
      .def("__repr__", [](const RobotHandle& r) {
        return "<manipopt.Robot '" + r.model->name() +
               "': " + std::to_string(r.model->num_joints()) + " joints, " + r.model->base_link() +
               " -> " + r.model->tip_link() + ">";
      });
}

}  // namespace manipopt::python
