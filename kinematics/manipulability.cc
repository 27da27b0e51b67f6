// Yoshikawa index and gradient: Cholesky fast path, SVD product form near singularities.
#include <manipopt/kinematics/manipulability.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace manipopt {
namespace {

using RowBlock =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
using Gram =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;
using Svd = Eigen::JacobiSVD<RowBlock>;

// The Cholesky formulas lose digits in proportion to cond(G) = (σ_max/σ_min)², G the Gram
// matrix. 1/(tr G · tr G⁻¹) is a cheap lower bound on 1/cond(G) (within a factor k² of it);
// below this bound (σ_min/σ_max ≲ 3e-4 at worst, errors ≲ 1e-9 relative) the SVD product form
// takes over. Cholesky pivots alone are no safe test: they can stay large while σ_min is tiny.
constexpr double kCholeskyMinReciprocalCondition = 1e-7;

struct RowRange {
  int first;
  int count;
};

RowRange Range(ManipulabilityRows rows) {
  switch (rows) {
    case ManipulabilityRows::kTranslational:
      return {0, 3};
    case ManipulabilityRows::kRotational:
      return {3, 3};
    case ManipulabilityRows::kAll:
      break;
  }
  return {0, 6};
}

// ∂m/∂q_j = ⟨∂A/∂q_j, B⟩_F for every j (A the rows `range` of J, B of A's shape), in O(n)
// from the columns [v_k; ω_k] of J, without forming ∂J (docs/kinematics.md). With B's columns
// [b_k; β_k] (zero outside the range), the closed form of ∂J/∂q_j gives
//   ⟨∂J/∂q_j, B⟩ = ω_j · Σ_{k≥j} (v_k × b_k + ω_k × β_k) + v_j · Σ_{k<j} (b_k × ω_k),
// for revolute (ω_j = z_j) and prismatic (ω_j = 0) joints alike: a suffix and a prefix sum.
template <typename Block>
void Contract(const Jacobian& jacobian, const RowRange& range, const Block& b,
              JointVector* gradient) {
  const int n = static_cast<int>(jacobian.cols());
  const bool linear = range.first == 0, angular = range.first + range.count == 6;
  // Column k of B split into its linear and angular rows (zero for rows not in the range).
  auto linear_part = [&](int k) -> Eigen::Vector3d {
    return linear ? Eigen::Vector3d(b.template block<3, 1>(0, k)) : Eigen::Vector3d::Zero();
  };
  auto angular_part = [&](int k) -> Eigen::Vector3d {
    return angular ? Eigen::Vector3d(b.template block<3, 1>(range.count - 3, k))
                   : Eigen::Vector3d::Zero();
  };
  gradient->resize(n);
  Eigen::Vector3d suffix = Eigen::Vector3d::Zero();
  for (int j = n - 1; j >= 0; --j) {
    const Eigen::Vector3d v = jacobian.col(j).head<3>(), w = jacobian.col(j).tail<3>();
    suffix += v.cross(linear_part(j)) + w.cross(angular_part(j));
    (*gradient)[j] = w.dot(suffix);
  }
  Eigen::Vector3d prefix = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d v = jacobian.col(j).head<3>(), w = jacobian.col(j).tail<3>();
    (*gradient)[j] += v.dot(prefix);
    prefix += linear_part(j).cross(w);
  }
}

// L⁻¹ of a lower-triangular L by forward substitution. Written out because Eigen's triangular
// solves dispatch to its blocked kernel even for fixed 6×6 sizes, which cost more here than the
// arithmetic.
template <typename Square>
Square LowerInverse(const Square& l) {
  const int k = static_cast<int>(l.rows());
  Square inverse = Square::Zero(k, k);
  for (int c = 0; c < k; ++c) {
    inverse(c, c) = 1.0 / l(c, c);
    for (int r = c + 1; r < k; ++r) {
      double sum = 0.0;
      for (int m = c; m < r; ++m) sum += l(r, m) * inverse(m, c);
      inverse(r, c) = -sum / l(r, r);
    }
  }
  return inverse;
}

// Cholesky path: m = Π L_ii and ∂m = m·tr(∂A A⁺) = ⟨∂A, m·G⁻¹A⟩ with G = AAᵀ (or ⟨∂A, m·AG⁻¹⟩
// with G = AᵀA if n < k). Block is a fixed-size type for the common shapes (so Eigen unrolls) or
// RowBlock otherwise. Returns false, leaving the SVD path to the caller, when G is too
// ill-conditioned for it.
template <typename Block, typename Gram, bool kWide>
bool CholeskyPath(const Jacobian& jacobian, const RowRange& range, double* index,
                  JointVector* gradient) {
  const Block a = jacobian.block(range.first, 0, range.count, jacobian.cols());
  Gram gram;
  if constexpr (kWide) {
    gram.noalias() = a * a.transpose();
  } else {
    gram.noalias() = a.transpose() * a;
  }
  const Eigen::LLT<Gram> llt(gram);
  if (llt.info() != Eigen::Success) return false;
  const Gram l = llt.matrixL();
  const Gram l_inverse = LowerInverse(l);
  // tr G⁻¹ = ‖L⁻¹‖²_F, so 1/(tr G · tr G⁻¹) is the conditioning bound described above.
  const double reciprocal_condition_bound = 1.0 / (gram.trace() * l_inverse.squaredNorm());
  if (!(reciprocal_condition_bound > kCholeskyMinReciprocalCondition)) return false;
  *index = l.diagonal().prod();
  if (!gradient) return true;
  const Gram g_inverse = l_inverse.transpose() * l_inverse;
  Block b(a.rows(), a.cols());
  if constexpr (kWide) {
    b.noalias() = *index * (g_inverse * a);
  } else {
    b.noalias() = *index * (a * g_inverse);
  }
  Contract(jacobian, range, b, gradient);
  return true;
}

// Square path (k = n, e.g. the full J of a 6-joint arm): m = |det A| and ∂m = ⟨∂A, m·A⁻ᵀ⟩,
// from one Gauss–Jordan inversion with partial pivoting. It skips the Gram matrix, so its error
// grows with cond(A), not cond(A)²; and ‖A‖²_F‖A⁻¹‖²_F = tr G · tr G⁻¹ gives the same
// conditioning test as the Cholesky path. Returns false at an exactly zero pivot.
template <int N>
bool SquarePath(const Jacobian& jacobian, const RowRange& range, double* index,
                JointVector* gradient) {
  // Row-major: the elimination works on whole rows, contiguous this way (213 → 121 ns for the
  // UR10's index, manipopt_bench_kinematics).
  using Square = Eigen::Matrix<double, N, N, Eigen::RowMajor>;
  const Square a = jacobian.block<N, N>(range.first, 0);
  Square work = a;
  Square inverse = Square::Identity();
  double determinant = 1.0;
  for (int c = 0; c < N; ++c) {
    int pivot = c;
    for (int r = c + 1; r < N; ++r) {
      if (std::abs(work(r, c)) > std::abs(work(pivot, c))) pivot = r;
    }
    if (work(pivot, c) == 0.0) return false;
    if (pivot != c) {
      work.row(pivot).swap(work.row(c));
      inverse.row(pivot).swap(inverse.row(c));
    }
    const double scale = 1.0 / work(c, c);
    determinant *= work(c, c);
    work.row(c) *= scale;
    inverse.row(c) *= scale;
    for (int r = 0; r < N; ++r) {
      const double f = work(r, c);
      if (r == c || f == 0.0) continue;
      work.row(r) -= f * work.row(c);
      inverse.row(r) -= f * inverse.row(c);
    }
  }
  const double reciprocal_condition_bound = 1.0 / (a.squaredNorm() * inverse.squaredNorm());
  if (!(reciprocal_condition_bound > kCholeskyMinReciprocalCondition)) return false;
  *index = std::abs(determinant);
  if (!gradient) return true;
  const Eigen::Matrix<double, N, N> b = *index * inverse.transpose();
  Contract(jacobian, range, b, gradient);
  return true;
}

// Fixed-size instantiations for the common shapes (so Eigen unrolls), dynamic otherwise.
bool DispatchCholeskyPath(const Jacobian& jacobian, const RowRange& range, double* index,
                          JointVector* gradient) {
  using Eigen::Matrix;
  using SmallGram = Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
  const int n = static_cast<int>(jacobian.cols());
  if (range.count == 6 && n == 6) return SquarePath<6>(jacobian, range, index, gradient);
  if (range.count == 3 && n == 3) return SquarePath<3>(jacobian, range, index, gradient);
  if (range.count == 6 && n == 7) {
    return CholeskyPath<Matrix<double, 6, 7>, Matrix<double, 6, 6>, true>(jacobian, range, index,
                                                                          gradient);
  }
  if (range.count == 3 && n == 6) {
    return CholeskyPath<Matrix<double, 3, 6>, Matrix<double, 3, 3>, true>(jacobian, range, index,
                                                                          gradient);
  }
  if (range.count == 3 && n == 7) {
    return CholeskyPath<Matrix<double, 3, 7>, Matrix<double, 3, 3>, true>(jacobian, range, index,
                                                                          gradient);
  }
  if (n >= range.count) {
    return CholeskyPath<RowBlock, SmallGram, true>(jacobian, range, index, gradient);
  }
  return CholeskyPath<RowBlock, Gram, false>(jacobian, range, index, gradient);
}

// SVD path, exact at and near singularities: from A = UΣVᵀ,
// ∂m = Σ_k (Π_{l≠k} σ_l) u_kᵀ ∂A v_k, so B = U diag(w) Vᵀ with w_k = Π_{l≠k} σ_l.
double SvdPath(const Jacobian& jacobian, const RowRange& range, JointVector* gradient) {
  const RowBlock a = jacobian.block(range.first, 0, range.count, jacobian.cols());
  const Svd svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sigma = svd.singularValues();
  const int k = static_cast<int>(sigma.size());
  // w_k from prefix and suffix products: no division, exact when some σ are zero.
  SingularValues prefix(k), w(k);
  double running = 1.0;
  for (int i = 0; i < k; ++i) {
    prefix[i] = running;
    running *= sigma[i];
  }
  const double index = running;
  running = 1.0;
  for (int i = k - 1; i >= 0; --i) {
    w[i] = prefix[i] * running;
    running *= sigma[i];
  }
  RowBlock b(a.rows(), a.cols());
  b.noalias() = svd.matrixU() * w.asDiagonal() * svd.matrixV().transpose();
  Contract(jacobian, range, b, gradient);
  return index;
}

// The smallest eigenvalue of a symmetric tridiagonal matrix (diagonal a, squared off-diagonal
// b2, size n) with eigenvalues in [0, ~1], by Laguerre's method on p(x) = det(T − xI) from
// x = 0. p has only real roots, so from the left of them all the iterates rise monotonically
// to the smallest and converge cubically (linearly only onto an exactly repeated root). p, p′
// and p″ come from the three-term recurrence of T's leading minors. NaN if it does not settle.
double SmallestTridiagonalEigenvalue(const double* a, const double* b2, int n) {
  double x = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    double p_prev = 1.0, p = a[0] - x;
    double d_prev = 0.0, d = -1.0;
    double s_prev = 0.0, s = 0.0;
    for (int k = 1; k < n; ++k) {
      const double c = a[k] - x;
      const double p_next = c * p - b2[k - 1] * p_prev;
      const double d_next = c * d - p - b2[k - 1] * d_prev;
      const double s_next = c * s - 2.0 * d - b2[k - 1] * s_prev;
      p_prev = p, p = p_next;
      d_prev = d, d = d_next;
      s_prev = s, s = s_next;
    }
    if (!(p > 0.0)) return x;  // at the root, or past it by rounding
    const double g = d / p;    // Σ 1/(x − λᵢ) < 0 left of every root
    const double h = g * g - s / p;
    const double spread = std::sqrt(std::max(0.0, (n - 1) * (n * h - g * g)));
    const double step = -n / (g - spread);
    if (!(step > 0.0)) return x;
    const double next = x + step;
    if (step <= 4.0 * std::numeric_limits<double>::epsilon() * next) return next;
    x = next;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The tridiagonal form QᵀGQ of a symmetric 6×6 matrix by Householder reflections (its diagonal a
// and squared off-diagonal b2), in plain loops: Eigen's blocked tridiagonalisation costs more
// than the eigenvalue itself at this size. Returns the Gershgorin bound on its largest
// eigenvalue.
double Tridiagonalize(const Eigen::Matrix<double, 6, 6>& gram, double* a, double* b2) {
  double m[6][6];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) m[r][c] = gram(r, c);
  }
  for (int k = 0; k < 4; ++k) {
    // The reflection that maps column k below the diagonal onto its first entry.
    double v[6] = {0.0};
    double norm2 = 0.0;
    for (int r = k + 1; r < 6; ++r) norm2 += m[r][k] * m[r][k];
    const double alpha = m[k + 1][k] > 0.0 ? -std::sqrt(norm2) : std::sqrt(norm2);
    for (int r = k + 1; r < 6; ++r) v[r] = m[r][k];
    v[k + 1] -= alpha;
    double v2 = 0.0;
    for (int r = k + 1; r < 6; ++r) v2 += v[r] * v[r];
    if (v2 == 0.0) continue;  // already tridiagonal in this column
    const double beta = 2.0 / v2;
    // The trailing block M ← M − v wᵀ − w vᵀ with p = βMv, w = p − (β/2)(pᵀv)v.
    double p[6] = {0.0};
    for (int r = k + 1; r < 6; ++r) {
      for (int c = k + 1; c < 6; ++c) p[r] += m[r][c] * v[c];
      p[r] *= beta;
    }
    double pv = 0.0;
    for (int r = k + 1; r < 6; ++r) pv += p[r] * v[r];
    double w[6] = {0.0};
    for (int r = k + 1; r < 6; ++r) w[r] = p[r] - 0.5 * beta * pv * v[r];
    for (int r = k + 1; r < 6; ++r) {
      for (int c = k + 1; c < 6; ++c) m[r][c] -= v[r] * w[c] + w[r] * v[c];
    }
    m[k + 1][k] = m[k][k + 1] = alpha;
  }
  double bound = 0.0;
  for (int k = 0; k < 6; ++k) {
    a[k] = m[k][k];
    const double left = k > 0 ? std::abs(m[k][k - 1]) : 0.0;
    const double right = k < 5 ? std::abs(m[k + 1][k]) : 0.0;
    bound = std::max(bound, a[k] + left + right);
    if (k < 5) b2[k] = m[k + 1][k] * m[k + 1][k];
  }
  return bound;
}

// JJᵀ of a 6-row J with at least 6 columns (every arm of 6 or more joints), with its smallest
// eigenvalue σ_min(J)² and the Gershgorin bound of its tridiagonal form on the largest.
struct WideGram {
  Eigen::Matrix<double, 6, 6> gram;
  double smallest = 0.0;
  double largest_bound = 0.0;
};

// The Gram-matrix formulas below hold to about this ratio λ_min/λ_max.
constexpr double kEigenMinRatio = 1e-6;

bool ComputeWideGram(const Jacobian& jacobian, WideGram* wide) {
  if (jacobian.rows() != 6 || jacobian.cols() < 6) return false;
  wide->gram.noalias() = jacobian * jacobian.transpose();
  double a[6], b2[5];
  const double bound = Tridiagonalize(wide->gram, a, b2);
  if (!(bound > 0.0) || !std::isfinite(bound)) return false;
  // Scaled to eigenvalues in [0, 1]: the minors' recurrence can then neither overflow nor
  // underflow.
  for (double& x : a) x /= bound;
  for (double& x : b2) x /= bound * bound;
  const double smallest = SmallestTridiagonalEigenvalue(a, b2, 6);
  if (!std::isfinite(smallest)) return false;
  wide->smallest = smallest * bound;
  wide->largest_bound = bound;
  return true;
}

// σ_min from all the Gram matrix's eigenvalues, or from the SVD where σ² loses digits.
double SmallestSingularValueByEigenSolver(const Jacobian& jacobian) {
  const RowBlock a = jacobian;
  Gram gram;
  if (a.cols() >= a.rows()) {
    gram.noalias() = a * a.transpose();
  } else {
    gram.noalias() = a.transpose() * a;
  }
  const Eigen::SelfAdjointEigenSolver<Gram> eigen(gram, Eigen::EigenvaluesOnly);
  const auto& lambda = eigen.eigenvalues();  // ascending
  if (eigen.info() == Eigen::Success && lambda[0] > kEigenMinRatio * lambda[lambda.size() - 1]) {
    return std::sqrt(lambda[0]);
  }
  const SingularValues sigma = ComputeSingularValues(jacobian, ManipulabilityRows::kAll);
  return sigma[sigma.size() - 1];
}

double SigmaMinFromGram(const Jacobian& jacobian, const WideGram* wide) {
  if (wide && wide->smallest > kEigenMinRatio * wide->largest_bound) {
    return std::sqrt(wide->smallest);
  }
  return SmallestSingularValueByEigenSolver(jacobian);
}

}  // namespace

const EnumNames<ManipulabilityRows>& ManipulabilityRowNames() {
  static const EnumNames<ManipulabilityRows> names = {
      {ManipulabilityRows::kAll, "all"},
      {ManipulabilityRows::kTranslational, "translational"},
      {ManipulabilityRows::kRotational, "rotational"}};
  return names;
}

double Manipulability(const Jacobian& jacobian, ManipulabilityRows rows) {
  double index = 0.0;
  if (DispatchCholeskyPath(jacobian, Range(rows), &index, nullptr)) return index;
  return ComputeSingularValues(jacobian, rows).prod();
}

double ManipulabilityWithGradient(const KinematicsData& data, ManipulabilityRows rows,
                                  JointVector* gradient) {
  const RowRange range = Range(rows);
  double index = 0.0;
  if (DispatchCholeskyPath(data.jacobian, range, &index, gradient)) return index;
  return SvdPath(data.jacobian, range, gradient);
}

SingularValues ComputeSingularValues(const Jacobian& jacobian, ManipulabilityRows rows) {
  const RowRange range = Range(rows);
  const RowBlock a = jacobian.middleRows(range.first, range.count);
  return Svd(a).singularValues();
}

double SmallestSingularValue(const Jacobian& jacobian) {
  WideGram wide;
  return SigmaMinFromGram(jacobian, ComputeWideGram(jacobian, &wide) ? &wide : nullptr);
}

double InverseCondition(const Jacobian& jacobian, ManipulabilityRows rows) {
  const SingularValues sigma = ComputeSingularValues(jacobian, rows);
  const double largest = sigma[0];
  return largest > 0.0 ? sigma[sigma.size() - 1] / largest : 0.0;
}

}  // namespace manipopt

namespace manipopt {

namespace {

// Below this λ_min/λ_max of JJᵀ the Cholesky solve for J⁺ẋ, whose errors are ≲ cond(JJᵀ)·eps,
// gives way to the SVD.
constexpr double kSpeedCholeskyMinRatio = 1e-8;

double LargestMagnitude(const JointVector& speed) {
  // A plain loop rather than lpNorm<Infinity>: GCC 12 misreads the packet reads of the
  // fixed-capacity vector as uninitialised (-Wmaybe-uninitialized); the value is the same.
  double largest = 0.0;
  for (Eigen::Index j = 0; j < speed.size(); ++j) largest = std::max(largest, std::abs(speed[j]));
  return largest;
}

double JointSpeedBySvd(const Jacobian& jacobian, const Twist& twist) {
  const RowBlock a = jacobian;
  const Svd svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sigma = svd.singularValues();
  // Directions with σ below this are numerically singular: a motion along them is impossible.
  const double cutoff = 1e-12 * std::max(1.0, sigma[0]);
  JointVector speed = JointVector::Zero(a.cols());
  Twist reached = Twist::Zero();
  for (int k = 0; k < sigma.size(); ++k) {
    if (sigma[k] <= cutoff) continue;
    const double along = svd.matrixU().col(k).dot(twist);
    reached += along * svd.matrixU().col(k);
    speed += (along / sigma[k]) * svd.matrixV().col(k);
  }
  if ((twist - reached).norm() > 1e-9 * std::max(twist.norm(), 1e-300)) {
    return std::numeric_limits<double>::infinity();
  }
  return speed.lpNorm<Eigen::Infinity>();
}

// J⁺ẋ = Jᵀ(JJᵀ)⁻¹ẋ through a Cholesky factorisation of the 6×6 Gram matrix when it is well
// conditioned (the usual case, and 10× cheaper than the SVD), else the SVD.
double JointSpeedFromGram(const Jacobian& jacobian, const Twist& twist, const WideGram* wide) {
  if (wide && wide->smallest > kSpeedCholeskyMinRatio * wide->largest_bound) {
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(wide->gram);
    if (llt.info() == Eigen::Success) {
      const Eigen::Matrix<double, 6, 1> y = llt.solve(twist);
      const JointVector speed = jacobian.transpose() * y;
      return LargestMagnitude(speed);
    }
  }
  return JointSpeedBySvd(jacobian, twist);
}

}  // namespace

double JointSpeedForTipTwist(const Jacobian& jacobian, const Twist& twist) {
  WideGram wide;
  return JointSpeedFromGram(jacobian, twist, ComputeWideGram(jacobian, &wide) ? &wide : nullptr);
}

SigmaMinAndJointSpeed ComputeSigmaMinAndJointSpeed(const Jacobian& jacobian, const Twist& twist) {
  WideGram wide;
  const bool have_gram = ComputeWideGram(jacobian, &wide);
  SigmaMinAndJointSpeed out;
  out.sigma_min = SigmaMinFromGram(jacobian, have_gram ? &wide : nullptr);
  out.joint_speed = JointSpeedFromGram(jacobian, twist, have_gram ? &wide : nullptr);
  return out;
}

std::string ManipulabilityUnit(const RobotModel& robot, ManipulabilityRows rows) {
  for (const Joint& joint : robot.joints()) {
    if (!joint.is_revolute()) return "mixed units";  // a prismatic column is dimensionless
  }
  // Each translational row of J is in m/rad, each rotational one dimensionless, and
  // m = √det(J Jᵀ) takes one factor per row.
  return rows == ManipulabilityRows::kRotational ? "1" : "m³";
}

}  // namespace manipopt
