// RRT-Connect through OMPL, made deterministic.
#include <manipopt/solver/gp/sampling_planner.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>

namespace manipopt {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's classes keep their generators protected: these subclasses seed them.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, unsigned seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

Eigen::VectorXd ToVector(const ob::State* state, int n) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(values, n);
}

}  // namespace

namespace {

// How far (joint space, L2 rad) from a start or goal nearer than the clearance the clearance
// asked for ramps back up to the full one.
constexpr double kNearEnd = 0.5;

SampledPath Plan(const RobotModel& robot, const CollisionScene& scene, const Eigen::VectorXd& start,
                 const Eigen::VectorXd& goal, const SamplingPlannerOptions& options) {
  // OMPL logs planner progress at INFO level on stderr; a library must stay quiet. Set once
  // (a static's initialisation is thread-safe): candidate plans run this on several threads.
  static const bool quiet = (ompl::msg::setLogLevel(ompl::msg::LOG_ERROR), true);
  (void)quiet;
  const int n = robot.num_joints();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = robot.joints()[j];
    bounds.setLow(j, joint.sampling_lower());
    bounds.setHigh(j, joint.sampling_upper());
  }
  space->setBounds(bounds);
  const unsigned seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });

  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  KinematicsData data(robot);  // the checker's workspace, reused for every state
  const ObstacleTree* tree = CurrentTree(scene);
  std::vector<BodyClearance> clearances;
  // The least clearance to the obstacles at q (kinematics left in `data`).
  auto least_clearance = [&](const Eigen::VectorXd& q) {
    ComputeForwardKinematics(robot, q, &data);
    ComputeClearances(robot, data, scene.bodies, scene.obstacles, options.clearance, &clearances,
                      tree);
    double least = INFINITY;
    for (const BodyClearance& c : clearances) least = std::min(least, c.distance);
    return least;
  };
  // Self-collision pairs need only be apart (links two joints apart pass close by design).
  auto apart = [&] { return PairsApart(robot, data, scene.bodies, scene.self_pairs); };
  // A start or goal nearer than the clearance (a grasp beside its object) may still be left and
  // reached: within kNearEnd of it the clearance asked for ramps up from half its own.
  struct End {
    Eigen::VectorXd q;
    double own = 0.0;
  };
  std::vector<End> near_ends;
  for (const Eigen::VectorXd* end : {&start, &goal}) {
    const double own = least_clearance(*end);
    if (own > 0.0 && own <= options.clearance && apart()) near_ends.push_back({*end, 0.5 * own});
  }
  int last_blocked = 0;  // the body that failed the last check, tested first in the next
  auto valid = [&](const Eigen::VectorXd& q) {
    double needed = options.clearance;
    for (const End& end : near_ends) {
      const double d = (q - end.q).norm();
      if (d < kNearEnd) {
        needed = std::min(needed, end.own + (options.clearance - end.own) * d / kNearEnd);
      }
    }
    // The obstacles first: among them most invalid states fail there, before the pairs; each
    // test stops at the first body too near.
    ComputeForwardKinematics(robot, q, &data);
    return ClearOfObstacles(robot, data, scene.bodies, scene.obstacles, needed, tree,
                            &last_blocked) &&
           apart();
  };
  setup.setStateValidityChecker(
      [&valid, n](const ob::State* state) { return valid(ToVector(state, n)); });
  const double extent = space->getMaximumExtent();
  if (!(extent > 0.0)) {
    SampledPath none;
    none.message = "the joint limits leave no room to plan in";
    return none;
  }
  si->setStateValidityCheckingResolution(std::min(1.0, options.resolution / extent));

  SampledPath result;
  if (!valid(start)) {
    result.message = "the start is in contact with an obstacle (or with itself)";
    return result;
  }
  if (!valid(goal)) {
    result.message = "the goal is in contact with an obstacle (or with itself)";
    return result;
  }
  ob::ScopedState<> from(space), to(space);
  for (int j = 0; j < n; ++j) {
    from[j] = start[j];
    to[j] = goal[j];
  }
  setup.setStartAndGoalStates(from, to);
  auto planner = std::make_shared<SeededRrtConnect>(si, seed);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();  // GNAT's pivots are random
  setup.setPlanner(planner);
  setup.setup();
  long iterations = 0;
  const ob::PlannerTerminationCondition stop(
      [&iterations, &options] { return ++iterations > options.max_iterations; });
  if (setup.solve(stop) != ob::PlannerStatus::EXACT_SOLUTION) {
    result.message = "RRT-Connect found no collision-free path in " +
                     std::to_string(options.max_iterations) + " iterations";
    return result;
  }
  og::PathGeometric path = setup.getSolutionPath();
  SeededSimplifier(si, seed).simplifyMax(path);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    result.points.push_back(ToVector(path.getState(i), n));
  }
  result.found = true;
  return result;
}

}  // namespace

SampledPath PlanCollisionFreePath(const RobotModel& robot, const CollisionScene& scene,
                                  const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                  const SamplingPlannerOptions& options) {
  // OMPL reports what it cannot do (degenerate bounds, say) by throwing: a failed search, not a
  // failed run.
  try {
    if (!(options.clearance > 0.0)) return Plan(robot, scene, start, goal, options);
    // A narrow passage (a hand between a cage's bars) may admit no path at the full clearance:
    // half the budget there (where the search succeeds it mostly takes a few hundred
    // iterations), then the whole budget at half the clearance; the optimiser's hinges then
    // widen the gap.
    SamplingPlannerOptions wide = options;
    wide.max_iterations = std::max(1L, options.max_iterations / 2);
    SampledPath path = Plan(robot, scene, start, goal, wide);
    if (path.found) return path;
    SamplingPlannerOptions narrower = options;
    narrower.clearance *= 0.5;
    SampledPath second = Plan(robot, scene, start, goal, narrower);
    if (second.found) {
      second.message = "found at half the clearance (" + std::to_string(narrower.clearance) +
                       " m): none at the full clearance in " + std::to_string(wide.max_iterations) +
                       " iterations";
      return second;
    }
    path.message += ", nor at half the clearance";
    return path;
  } catch (const ompl::Exception& e) {
    SampledPath failed;
    failed.message = std::string("OMPL: ") + e.what();
    return failed;
  }
}

}  // namespace manipopt
