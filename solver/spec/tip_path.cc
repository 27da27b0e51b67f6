// TipPath's interpolation and its file reader.
#include <manipopt/solver/spec/tip_path.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>

namespace manipopt {
namespace {

constexpr double kTimeSlack = 1e-9;

// The segment [times[k], times[k+1]] holding t (clamped), and where in it (0 … 1).
int Segment(const std::vector<double>& times, double t, double* fraction) {
  const int last = static_cast<int>(times.size()) - 1;
  if (last == 0) {
    *fraction = 0.0;
    return 0;
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  const int k = std::clamp(static_cast<int>(upper - times.begin()) - 1, 0, last - 1);
  *fraction = std::clamp((t - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0);
  return k;
}

void SegmentVelocity(const TipPath& path, int k, Eigen::Vector3d* linear,
                     Eigen::Vector3d* angular) {
  const double dt = path.times[k + 1] - path.times[k];
  *linear = (path.positions[k + 1] - path.positions[k]) / dt;
  angular->setZero();
  if (path.has_orientation()) {
    // Slerp turns at a constant rate about the base-frame axis of q₁q₀⁻¹ (the shorter way).
    Eigen::Quaterniond turn = path.orientations[k + 1] * path.orientations[k].conjugate();
    if (turn.w() < 0) turn.coeffs() = -turn.coeffs();
    const Eigen::AngleAxisd axis_angle(turn);
    *angular = axis_angle.angle() * axis_angle.axis() / dt;
  }
}

}  // namespace

bool TipPath::Covers(double t) const {
  return enabled() && t >= times.front() - kTimeSlack && t <= times.back() + kTimeSlack;
}

TipTarget TipPath::At(double t) const {
  TipTarget target;
  double s = 0.0;
  const int k = Segment(times, t, &s);
  const int next = std::min<int>(k + 1, static_cast<int>(times.size()) - 1);
  target.position = (1.0 - s) * positions[k] + s * positions[next];
  if (has_orientation()) {
    target.orientation = orientations[k].slerp(s, orientations[next]);
    target.free_axis = free_axis;
  }
  return target;
}

void TipPath::Velocity(double t, Eigen::Vector3d* linear, Eigen::Vector3d* angular) const {
  linear->setZero();
  angular->setZero();
  if (times.size() < 2) return;
  double s = 0.0;
  const int k = Segment(times, t, &s);
  SegmentVelocity(*this, k, linear, angular);
  // At an inner point, the mean of the segments on either side.
  const int neighbour = s <= 0.0 && k > 0                                    ? k - 1
                        : s >= 1.0 && k + 2 < static_cast<int>(times.size()) ? k + 1
                                                                             : -1;
  if (neighbour >= 0) {
    Eigen::Vector3d other_linear, other_angular;
    SegmentVelocity(*this, neighbour, &other_linear, &other_angular);
    *linear = 0.5 * (*linear + other_linear);
    *angular = 0.5 * (*angular + other_angular);
  }
}

std::vector<TipPathRow> ReadTipPathFile(const std::string& path, const std::string& key) {
  std::string text;
  try {
    text = ReadTextFile(path, "path");
  } catch (const Error& e) {
    throw Error(e.message(), e.file(), key);
  }
  return ParseTipPathRows(text, path, key);
}

std::vector<TipPathRow> ParseTipPathRows(const std::string& text, const std::string& path,
                                         const std::string& key) {
  std::vector<TipPathRow> rows;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::istringstream fields(line);
    std::string field;
    TipPathRow row;
    row.line = number;
    bool words = false;
    while (fields >> field) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0') {
        words = true;
        if (rows.empty() && row.values.empty()) continue;  // the header: column names
        throw Error("'" + field + "' is not a number (rows are t, x, y, z[, qx, qy, qz, qw])", path,
                    key, number);
      }
      if (!std::isfinite(value)) throw Error("values must be finite numbers", path, key, number);
      row.values.push_back(value);
    }
    if (words && row.values.empty()) continue;
    if (words) {
      throw Error("a header line holds names only (rows are t, x, y, z[, qx, qy, qz, qw])", path,
                  key, number);
    }
    if (!row.values.empty()) rows.push_back(row);
  }
  if (rows.empty()) throw Error("holds no path points", path, key);
  return rows;
}

}  // namespace manipopt
