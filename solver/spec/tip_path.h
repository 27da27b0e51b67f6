// TipPath: a timed tip path (`end_effector_path`), the target the tip follows between the
// path's first and last time. Between two points the target moves linearly at constant speed,
// the orientation by slerp (constant angular velocity).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/kinematics/inverse_kinematics.h>  // FreeAxis, TipTarget

namespace manipopt {

struct TipPath {
  std::vector<double> times;                     ///< strictly increasing [s] from the start
  std::vector<Eigen::Vector3d> positions;        ///< base frame [m]
  std::vector<Eigen::Quaterniond> orientations;  ///< empty: position only; else one per point
  FreeAxis free_axis = FreeAxis::kNone;          ///< with orientations: keep one tool axis only
  std::string file;                              ///< the file the points came from; empty: inline
  std::vector<int> file_lines;                   ///< with a file: each point's line in it
  std::optional<double> position_tolerance;      ///< none: requirements.tip_tolerance
  double orientation_tolerance = 0.01;           ///< [rad]
  double covariance = 1e-8;                      ///< σ² [m²] of each point's position residual
  double orientation_covariance = 1e-6;          ///< σ² [rad²] of its rotation residual

  bool enabled() const { return !times.empty(); }
  bool has_orientation() const { return !orientations.empty(); }
  /// True for t in [first time, last time] (to 1e-9 s).
  bool Covers(double t) const;
  /// The target at time t (clamped to the path's time span).
  TipTarget At(double t) const;
  /// The target's linear velocity [m/s] and angular velocity [rad/s] (base frame) at t: the
  /// segment's; at a point between two segments, their mean.
  void Velocity(double t, Eigen::Vector3d* linear, Eigen::Vector3d* angular) const;
};

/// One row of a path file: t, x, y, z and optionally qx, qy, qz, qw.
struct TipPathRow {
  int line = 0;  ///< 1-based line in the file
  std::vector<double> values;
};

/// \brief The rows of a CSV (or whitespace-separated) path file: a header line of names, blank
/// lines and `#` comments are skipped. Throws manipopt::Error naming the file and line for a
/// field that is not a finite number; `key` is the config key the file was given under.
std::vector<TipPathRow> ReadTipPathFile(const std::string& path, const std::string& key);
/// \brief The same from the file's text; `path` names it in errors.
std::vector<TipPathRow> ParseTipPathRows(const std::string& text, const std::string& path,
                                         const std::string& key);

}  // namespace manipopt
