// The clutter benchmark (docs/benchmarks.md, "Clutter"): seeded scenes of shelves, cubbies,
// bins, cages and tables with random objects in front of the bundled Panda, UR10 and iiwa14;
// each problem a grasp-approach pose and its collision-free IK configuration, written as the
// YAML a user would write, and planned through the same Planner as the CLI.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "harness/harness.h"

namespace manipopt::bench {

/// The scene families, in the table's order.
const std::vector<std::string>& ClutterFamilies();  ///< shelf, cubby, bin, cage, table

struct ClutterOptions {
  int per_family = 4;  ///< problems per family and robot
  std::uint64_t seed = 1;
  std::vector<std::string> robots = {"panda", "ur10", "iiwa14"};
  std::vector<std::string> overrides;  ///< `key=value`, applied to every run
  int jobs = 1;                        ///< runs at once (each run still uses solver.threads)
};

/// \brief One problem: the scene and start, with the goal as a pose (`pose_yaml`) and as the
/// configuration (`joint_yaml`) of the pose's collision-free IK solution with the most
/// clearance.
struct ClutterProblem {
  std::string name;  ///< family_robot_index
  std::string family, robot;
  std::string pose_yaml, joint_yaml;
  std::string controller_yaml;  ///< the pose goal from a free start velocity (the Zhang QP)
};

/// \brief per_family problems for each family and robot, drawn from `seed` (a 64-bit Mersenne
/// Twister, no std:: distributions: the same problems on every platform). A draw is kept when
/// the start is collision-free and the goal pose has an IK solution at least 1 cm from every
/// obstacle. A family and robot that 200 draws give no such problem for is left out, and said
/// in `skipped`.
std::vector<ClutterProblem> MakeClutterProblems(const ClutterOptions& options,
                                                std::vector<std::string>* skipped);

/// How a problem is planned: the pose goal through the planner's candidates (the set-up for
/// clutter), the pose goal from the default straight line, the joint goal through the planner,
/// the planner's path alone (one seed, no optimisation), and the Zhang QP to the pose's position.
enum class ClutterMethod { kPosePlanner, kPoseStraightLine, kJointPlanner, kPathAlone, kZhangQp };
const std::vector<ClutterMethod>& AllClutterMethods();
const char* ToString(ClutterMethod method);
bool ParseClutterMethod(const std::string& name, ClutterMethod* method);

struct ClutterOutcome {
  int problem = 0;
  ClutterMethod method = ClutterMethod::kPosePlanner;
  bool solved = false;
  std::string failure;            ///< unmet requirements or the error; empty when solved
  bool initial_feasible = false;  ///< the initial trajectory met every requirement
  double time_s = 0.0;            ///< Report::timing_ms.total
  double m_avg = 0.0, m_min = 0.0;
};

/// The YAML a method plans: the problem's, with the method's keys and `overrides`.
std::string ClutterYaml(const ClutterProblem& problem, ClutterMethod method);

/// Every method on every problem, `options.jobs` at a time; outcomes in problem-major order.
std::vector<ClutterOutcome> RunClutter(const std::vector<ClutterProblem>& problems,
                                       const std::vector<ClutterMethod>& methods,
                                       const ClutterOptions& options, const Progress& progress);

/// The table: per family and method, success %, median and p90 time, m avg and min m over the
/// successes (means), then all families.
void WriteClutterTable(const std::vector<ClutterProblem>& problems,
                       const std::vector<ClutterMethod>& methods,
                       const std::vector<ClutterOutcome>& outcomes, std::ostream& out);
/// One CSV row per problem and method.
void WriteClutterCsv(const std::vector<ClutterProblem>& problems,
                     const std::vector<ClutterOutcome>& outcomes, std::ostream& out);

}  // namespace manipopt::bench
