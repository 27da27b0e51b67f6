// ProblemSpec::Validate: one place for every semantic check, with the key path of each.
#include "solver/problem_spec.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "core/error.h"

namespace manipopt {
namespace {

void Require(bool ok, const std::string& key, const std::string& message) {
  if (!ok) throw Error(message, "", key);
}

void RequirePositive(double value, const std::string& key) {
  Require(std::isfinite(value) && value > 0.0, key, "must be a finite number > 0");
}

void RequireJointVector(const Eigen::VectorXd& v, int n, const std::string& key) {
  Require(v.size() == n, key,
          "needs " + std::to_string(n) + " values (one per joint), got " + std::to_string(v.size()));
  Require(v.allFinite(), key, "values must be finite");
}

void ValidateBoundary(const BoundarySpec& b, int n, const std::string& key) {
  RequireJointVector(b.position, n, key + ".position");
  if (b.velocity.size() > 0) RequireJointVector(b.velocity, n, key + ".velocity");
  RequirePositive(b.covariance, key + ".covariance");
  RequirePositive(b.velocity_covariance, key + ".velocity_covariance");
}

}  // namespace

Eigen::MatrixXd ProblemSpec::QcMatrix(int num_joints) const {
  if (trajectory.qc.size() > 0) return trajectory.qc;
  return trajectory.qc_scale * Eigen::MatrixXd::Identity(num_joints, num_joints);
}

void ProblemSpec::Validate(const RobotModel& robot) const {
  const int n = robot.num_joints();
  RequirePositive(trajectory.duration, "trajectory.duration");
  Require(trajectory.support_states >= 2 && trajectory.support_states <= 10000,
          "trajectory.support_states", "must be an integer from 2 to 10000");
  Require(trajectory.interpolated_per_interval >= 0 && trajectory.interpolated_per_interval <= 1000,
          "trajectory.interpolated_per_interval", "must be an integer from 0 to 1000");
  if (trajectory.qc.size() > 0) {
    Require(trajectory.qc.rows() == n && trajectory.qc.cols() == n, "trajectory.qc",
            "a matrix Qc must be " + std::to_string(n) + "×" + std::to_string(n));
    Require(trajectory.qc.allFinite(), "trajectory.qc", "values must be finite");
    Require((trajectory.qc - trajectory.qc.transpose()).norm() <= 1e-12 * trajectory.qc.norm(),
            "trajectory.qc", "must be symmetric");
    Require(trajectory.qc.llt().info() == Eigen::Success &&
                trajectory.qc.llt().matrixLLT().diagonal().minCoeff() > 0.0,
            "trajectory.qc", "must be positive definite");
  } else {
    RequirePositive(trajectory.qc_scale, "trajectory.qc");
  }
  ValidateBoundary(start, n, "start");
  ValidateBoundary(goal, n, "goal");

  RequirePositive(manipulability.covariance, "manipulability.covariance");
  RequirePositive(manipulability.c, "manipulability.c");
  if (!std::isnan(manipulability.m_max)) RequirePositive(manipulability.m_max, "manipulability.m_max");

  for (size_t i = 0; i < state_priors.size(); ++i) {
    const StatePriorSpec& p = state_priors[i];
    const std::string key = "state_priors." + std::to_string(i);
    Require(p.index >= 0 && p.index < trajectory.support_states, key + ".index",
            "must be a support state index from 0 to " +
                std::to_string(trajectory.support_states - 1));
    if (!p.mean_from_initial) RequireJointVector(p.position, n, key + ".mean");
    RequirePositive(p.covariance, key + ".covariance");
    if (!std::isnan(p.velocity_covariance)) {
      RequirePositive(p.velocity_covariance, key + ".velocity_covariance");
    }
  }

  RequirePositive(limits.covariance, "limits.covariance");
  Require(std::isfinite(limits.margin) && limits.margin >= 0.0, "limits.margin",
          "must be a finite number >= 0");
  if (limits.max_velocity.size() > 1) {
    RequireJointVector(limits.max_velocity, n, "limits.max_velocity");
  }
  if (limits.max_velocity.size() > 0) {
    Require(limits.max_velocity.minCoeff() > 0.0, "limits.max_velocity", "values must be > 0");
  }
  for (int j = 0; j < n; ++j) {
    const Joint& joint = robot.joints()[j];
    if (joint.has_position_limits() && limits.position) {
      Require(joint.upper - joint.lower > 2 * limits.margin, "limits.margin",
              "leaves no room between the limits of joint '" + joint.name + "'");
    }
  }

  if (initialization.kind == InitializationSpec::Kind::kWaypoints) {
    Require(!initialization.waypoints.empty(), "initialization.waypoints",
            "`waypoints` initialisation needs at least one waypoint");
  }
  for (size_t i = 0; i < initialization.waypoints.size(); ++i) {
    RequireJointVector(initialization.waypoints[i], n,
                       "initialization.waypoints." + std::to_string(i));
  }

  Require(solver.max_iterations >= 0 && solver.max_iterations <= 100000, "solver.max_iterations",
          "must be an integer from 0 to 100000");
  RequirePositive(solver.function_tolerance, "solver.function_tolerance");
  RequirePositive(solver.gradient_tolerance, "solver.gradient_tolerance");
  RequirePositive(solver.parameter_tolerance, "solver.parameter_tolerance");

  RequirePositive(output.dt, "output.dt");
  Require(trajectory.duration / output.dt <= 1e6, "output.dt",
          "gives more than a million samples over the duration");
  RequirePositive(requirements.boundary_tolerance, "requirements.boundary_tolerance");
  Require(std::isfinite(requirements.limit_tolerance) && requirements.limit_tolerance >= 0.0,
          "requirements.limit_tolerance", "must be a finite number >= 0");
}

const char* ToString(SolverSpec::LinearSolver solver) {
  switch (solver) {
    case SolverSpec::LinearSolver::kDenseQr: return "dense_qr";
    case SolverSpec::LinearSolver::kDenseNormalCholesky: return "dense_normal_cholesky";
    case SolverSpec::LinearSolver::kSparseNormalCholesky: return "sparse_normal_cholesky";
    case SolverSpec::LinearSolver::kAuto: break;
  }
  return "auto";
}

const char* ToString(InitializationSpec::Kind kind) {
  return kind == InitializationSpec::Kind::kWaypoints ? "waypoints" : "straight_line";
}

}  // namespace manipopt
