// Limit hinges.
#include <manipopt/factors/limit_factors.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <manipopt/core/gp_prior.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

void EvaluateLimitHinge(const LimitHinge& hinge, const double* x, double* residual, double* d) {
  const int n = static_cast<int>(hinge.lower.size());
  double squared = 0.0;
  for (int j = 0; j < n; ++j) {
    const double lo = hinge.lower[j] + hinge.margin;
    const double hi = hinge.upper[j] - hinge.margin;
    // Signed excess: ∂‖c‖²/∂x_j = 2·excess_j.
    const double excess = x[j] < lo ? x[j] - lo : x[j] > hi ? x[j] - hi : 0.0;
    squared += excess * excess;
    if (d) d[j] = excess;
  }
  const double norm = std::sqrt(squared);
  residual[0] = norm / hinge.sigma;
  if (d) {
    const double scale = norm > 0.0 ? 1.0 / (norm * hinge.sigma) : 0.0;
    for (int j = 0; j < n; ++j) d[j] *= scale;
  }
}

void EvaluateLargestAndRest(const LimitHinge& hinge, const double* x, double* residuals,
                            double* d) {
  const int n = static_cast<int>(hinge.lower.size());
  double excess[kMaxJoints] = {};
  for (int j = 0; j < n; ++j) {
    const double lo = hinge.lower[j] + hinge.margin;
    const double hi = hinge.upper[j] - hinge.margin;
    excess[j] = x[j] < lo ? x[j] - lo : x[j] > hi ? x[j] - hi : 0.0;
  }
  FoldLargestAndRest(excess, n, hinge.sigma, residuals, d);
}

void FoldLargestAndRest(const double* excess, int n, double sigma, double* residuals, double* d) {
  int largest = 0;
  for (int j = 0; j < n; ++j) {
    if (std::abs(excess[j]) > std::abs(excess[largest])) largest = j;  // ties: the first joint
  }
  // Magnitudes, so that the rows do not jump where two joints swap places.
  residuals[0] = std::abs(excess[largest]) / sigma;
  double rest = 0.0;
  for (int j = 0; j < n; ++j) {
    if (j != largest) rest += excess[j] * excess[j];
  }
  rest = std::sqrt(rest);
  residuals[1] = rest / sigma;
  if (!d) return;
  if (excess[largest] != 0.0) d[largest] = std::copysign(1.0 / sigma, excess[largest]);
  for (int j = 0; rest > 0.0 && j < n; ++j) {
    if (j != largest) d[n + j] = excess[j] / (rest * sigma);
  }
}

namespace {

int CheckedSize(const LimitHinge& hinge) {
  if (hinge.lower.size() != hinge.upper.size() || !(hinge.sigma > 0.0) || !(hinge.margin >= 0.0)) {
    throw std::invalid_argument("LimitHinge: sizes must match, sigma > 0, margin >= 0");
  }
  return static_cast<int>(hinge.lower.size());
}

}  // namespace

LimitFactor::LimitFactor(Quantity quantity, const LimitHinge& hinge,
                         std::vector<EvaluationPoint> points)
    : PointFactor(CheckedSize(hinge), quantity == Quantity::kPosition ? 1 : 2, std::move(points),
                  quantity == Quantity::kPosition ? Rows::kPooled : Rows::kPerPoint),
      quantity_(quantity),
      hinge_(hinge) {}

bool LimitFactor::EvaluateState(int, const double* position, const double* velocity,
                                double* residuals, double* d_position, double* d_velocity) const {
  if (quantity_ == Quantity::kPosition) {
    EvaluateLimitHinge(hinge_, position, residuals, d_position);
  } else {
    EvaluateLargestAndRest(hinge_, velocity, residuals, d_velocity);
  }
  return true;
}

AccelerationLimitFactor::AccelerationLimitFactor(const LimitHinge& hinge, double interval)
    : hinge_(hinge), dt_(interval), n_(CheckedSize(hinge)) {
  if (!(interval > 0.0) || !std::isfinite(interval) || n_ > kMaxJoints) {
    throw std::invalid_argument("AccelerationLimitFactor: interval > 0, at most kMaxJoints");
  }
  set_num_residuals(4);
  mutable_parameter_block_sizes()->assign(2, 2 * n_);
}

bool AccelerationLimitFactor::Evaluate(double const* const* parameters, double* residuals,
                                       double** jacobians) const {
  const int n = n_;
  const double* x0 = parameters[0];
  const double* x1 = parameters[1];
  const double inv = 1.0 / dt_, inv2 = inv * inv;
  // θ̈ at both ends of the interval (fixed capacity: nothing allocates per evaluation).
  double start[kMaxJoints], end[kMaxJoints];
  for (int j = 0; j < n; ++j) {
    const double rise = x1[j] - x0[j];
    start[j] = 6.0 * rise * inv2 - (4.0 * x0[n + j] + 2.0 * x1[n + j]) * inv;
    end[j] = -6.0 * rise * inv2 + (2.0 * x0[n + j] + 4.0 * x1[n + j]) * inv;
  }
  const bool want = jacobians && (jacobians[0] || jacobians[1]);
  // Two rows per end (the largest excess, the rest): d_ends[e] is 2 × n, row-major.
  double d_ends[2][2 * kMaxJoints] = {};
  EvaluateLargestAndRest(hinge_, start, &residuals[0], want ? d_ends[0] : nullptr);
  EvaluateLargestAndRest(hinge_, end, &residuals[2], want ? d_ends[1] : nullptr);
  if (!want) {
    return std::isfinite(residuals[0]) && std::isfinite(residuals[1]) &&
           std::isfinite(residuals[2]) && std::isfinite(residuals[3]);
  }
  // ∂θ̈/∂(θᵢ, θ̇ᵢ, θᵢ₊₁, θ̇ᵢ₊₁) per joint, for each end:
  //   start: (−6/Δ², −4/Δ, 6/Δ², −2/Δ);  end: (6/Δ², 2/Δ, −6/Δ², 4/Δ).
  const double d_by[2][2][2] = {{{-6.0 * inv2, -4.0 * inv}, {6.0 * inv2, -2.0 * inv}},
                                {{6.0 * inv2, 2.0 * inv}, {-6.0 * inv2, 4.0 * inv}}};
  for (int b = 0; b < 2; ++b) {
    double* J = jacobians[b];  // 4 × 2n, row-major
    if (!J) continue;
    for (int e = 0; e < 2; ++e) {
      for (int row = 0; row < 2; ++row) {
        double* out = J + (2 * e + row) * 2 * n;
        for (int j = 0; j < n; ++j) {
          const double d = d_ends[e][row * n + j];
          out[j] = d * d_by[e][b][0];
          out[n + j] = d * d_by[e][b][1];
        }
      }
    }
  }
  return std::isfinite(residuals[0]) && std::isfinite(residuals[1]) &&
         std::isfinite(residuals[2]) && std::isfinite(residuals[3]);
}

PeakLimitFactor::PeakLimitFactor(const LimitHinge& hinge, double interval, PeakOf quantity)
    : hinge_(hinge), dt_(interval), quantity_(quantity), n_(CheckedSize(hinge)) {
  if (!(interval > 0.0) || !std::isfinite(interval) || n_ > kMaxJoints) {
    throw std::invalid_argument("PeakLimitFactor: interval > 0, at most kMaxJoints");
  }
  set_num_residuals(2);
  mutable_parameter_block_sizes()->assign(2, 2 * n_);
}

bool PeakLimitFactor::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  const int n = n_;
  const double* x0 = parameters[0];
  const double* x1 = parameters[1];
  for (int k = 0; k < 2 * n; ++k) {
    if (!std::isfinite(x0[k]) || !std::isfinite(x1[k])) return false;
  }
  const bool speed = quantity_ == PeakOf::kSpeed;
  // Per joint: the signed excess, the peak's time (−1: none) and which end is the reference
  // (−1: the limit, 0: the start's value, 1: the end's).
  double excess[kMaxJoints] = {};
  double peak_time[kMaxJoints];
  int reference[kMaxJoints];
  for (int j = 0; j < n; ++j) {
    peak_time[j] = -1.0;
    reference[j] = -1;
    // In s = τ/Δ: θ(s) = h00 a + h10 b + h01 c + h11 d with b, d the velocities times Δ,
    // θ'(s) = A s² + B s + C and θ̇ = θ'/Δ.
    const double a = x0[j], b = x0[n + j] * dt_, c = x1[j], d = x1[n + j] * dt_;
    const double A = 6.0 * (a - c) + 3.0 * (b + d), B = 6.0 * (c - a) - 4.0 * b - 2.0 * d, C = b;
    // The interior stationary points: of θ, the roots of θ'; of θ̇, the one root of θ''.
    double roots[2];
    int count = 0;
    if (speed) {
      if (A != 0.0) roots[count++] = -B / (2.0 * A);
    } else if (std::abs(A) > 1e-12 * (std::abs(B) + std::abs(C) + 1e-300)) {
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0.0) {
        // The stable pair of roots: q = −(B + sign(B)√disc)/2, s = q/A and C/q.
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        if (q != 0.0) roots[count++] = C / q;
        roots[count++] = q / A;
      }
    } else if (B != 0.0) {
      roots[count++] = -C / B;
    }
    const double start = speed ? x0[n + j] : a, end = speed ? x1[n + j] : c;
    const double hi = std::max({hinge_.upper[j] - hinge_.margin, start, end});
    const double lo = std::min({hinge_.lower[j] + hinge_.margin, start, end});
    for (int r = 0; r < count; ++r) {
      const double s = roots[r];
      if (!(s > 0.0 && s < 1.0)) continue;
      const double s2 = s * s, s3 = s2 * s;
      const double value = speed ? (A * s2 + B * s + C) / dt_
                                 : (1 - 3 * s2 + 2 * s3) * a + (s - 2 * s2 + s3) * b +
                                       (3 * s2 - 2 * s3) * c + (s3 - s2) * d;
      const double over = value > hi ? value - hi : value < lo ? value - lo : 0.0;
      if (std::abs(over) > std::abs(excess[j])) {
        excess[j] = over;
        peak_time[j] = s * dt_;
        const double ref = over > 0.0 ? hi : lo;
        reference[j] =
            ref == hinge_.upper[j] - hinge_.margin || ref == hinge_.lower[j] + hinge_.margin ? -1
            : ref == start                                                                   ? 0
                                                                                             : 1;
      }
    }
  }
  const bool want = jacobians && (jacobians[0] || jacobians[1]);
  double d_excess[2 * kMaxJoints] = {};  // 2 × n, row-major: ∂rows/∂excess_j
  FoldLargestAndRest(excess, n, hinge_.sigma, residuals, want ? d_excess : nullptr);
  if (!want) return std::isfinite(residuals[0]) && std::isfinite(residuals[1]);
  for (int b = 0; b < 2; ++b) {
    if (jacobians[b]) std::fill(jacobians[b], jacobians[b] + 2 * 2 * n, 0.0);
  }
  for (int j = 0; j < n; ++j) {
    if (peak_time[j] < 0.0) continue;
    // ∂excess_j/∂(θᵢ, θ̇ᵢ, θᵢ₊₁, θ̇ᵢ₊₁): the Hermite weights of θ (or θ̇) at the peak, less the
    // reference end's value.
    const HermiteWeights w = ComputeHermiteWeights(peak_time[j], dt_);
    const int row = speed ? 1 : 0;
    double by[2][2] = {{w.lambda(row, 0), w.lambda(row, 1)}, {w.psi(row, 0), w.psi(row, 1)}};
    if (reference[j] >= 0) by[reference[j]][row] -= 1.0;
    for (int b = 0; b < 2; ++b) {
      double* J = jacobians[b];  // 2 × 2n, row-major
      if (!J) continue;
      for (int r = 0; r < 2; ++r) {
        J[r * 2 * n + j] = d_excess[r * n + j] * by[b][0];
        J[r * 2 * n + n + j] = d_excess[r * n + j] * by[b][1];
      }
    }
  }
  return std::isfinite(residuals[0]) && std::isfinite(residuals[1]);
}

}  // namespace manipopt
