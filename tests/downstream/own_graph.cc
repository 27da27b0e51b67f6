// A factor graph of one's own from manipopt's factors (manipopt::factors, which brings Ceres):
// two support states of a 2-joint arm joined by the GP prior, the first held, the second pulled
// to rest by the prior alone. Exits 0 when Ceres drives the cost to zero.
#include <cstdio>

#include <ceres/ceres.h>

#include <manipopt/factors/gp_prior_factor.h>

int main() {
  double first[4] = {0.0, 0.5, 0.0, 0.0};  // [θ; θ̇]
  double second[4] = {1.0, -1.0, 2.0, 2.0};
  ceres::Problem problem;
  problem.AddResidualBlock(new manipopt::GpPriorFactor(1.0, Eigen::MatrixXd::Identity(2, 2)),
                           nullptr, first, second);
  problem.SetParameterBlockConstant(first);
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  std::printf("GP prior cost %g -> %g\n", summary.initial_cost, summary.final_cost);
  return summary.final_cost < 1e-12 ? 0 : 1;
}
