// Receding-horizon replanning: plan a scenario, then, while the robot executes it, replan from
// the current time each time the goal moves, warm-started from the plan being executed.
// Usage: replan_warm path/to/scenario.yaml   (a scenario with a joint-space goal, e.g. the
// bundled configs/scenarios/fig3_goal_config.yaml)
#include <iostream>

#include <manipopt/manipopt.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: replan_warm SCENARIO.yaml\n";
    return 2;
  }
  try {
    const manipopt::LoadedProblem problem = manipopt::LoadProblem(argv[1]);
    manipopt::ProblemSpec spec = problem.spec;
    manipopt::PlanResult plan = manipopt::Planner(spec, problem.robot, problem.geometry).Plan();
    std::cout << "first plan: " << manipopt::ToString(plan.report.status) << ", "
              << plan.report.iterations << " iterations, " << plan.report.timing_ms.total
              << " ms, duration " << plan.optimized.end_time() << " s\n";
    bool all_solved = plan.report.status == manipopt::PlanStatus::kSolved;

    // Twice during execution the goal moves by 0.05 rad on the first joint; the robot is then
    // 2 s into the plan it is executing.
    for (int round = 1; round <= 2 && all_solved; ++round) {
      const double now = 2.0;
      manipopt::Replan replan = manipopt::ReplanFrom(spec, plan.optimized, now);
      replan.spec.goal.position[0] += 0.05;
      const manipopt::PlanResult next =
          manipopt::Planner(replan.spec, problem.robot, problem.geometry).Plan(replan.warm_start);
      std::cout << "replan " << round << " at t = " << now
                << " s: " << manipopt::ToString(next.report.status) << ", "
                << next.report.iterations << " iterations, " << next.report.timing_ms.total
                << " ms, " << next.optimized.end_time() << " s left\n";
      all_solved = next.report.status == manipopt::PlanStatus::kSolved;
      spec = replan.spec;
      plan = next;
    }
    return all_solved ? 0 : 1;
  } catch (const manipopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
