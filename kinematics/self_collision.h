// The default self-collision pairs: which pairs of the robot's links are worth checking against
// each other, chosen as MoveIt's setup assistant chooses them, by sampling configurations.
#pragma once

#include <utility>
#include <vector>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// How the link pairs were chosen (docs/collision.md, "Self-collision").
struct SelfCollisionSampling {
  int samples = 2000;  ///< configurations drawn uniformly within the joint limits
  unsigned seed = 1;   ///< of the draws: the same robot always gives the same pairs
  /// A pair that no sample brings nearer than this is taken never to meet [m].
  double never_near = 0.05;
};

struct SelfCollisionPairs {
  std::vector<std::pair<int, int>> links;   ///< link index pairs checked (RobotModel::links())
  std::vector<std::pair<int, int>> bodies;  ///< their body index pairs, every body of each link
  int never_near = 0;        ///< candidate link pairs left out: no sample brought them near
  int always_touching = 0;   ///< left out: in contact in every sample (they cannot part)
  int touching_at_zero = 0;  ///< left out: in contact at the zero configuration (the fit's)
};

/// \brief Every pair (body of link_a, body of link_b), as indices into `bodies`, appended.
void AppendBodyPairs(const std::vector<RobotBody>& bodies, int link_a, int link_b,
                     std::vector<std::pair<int, int>>* pairs);

/// \brief The link pairs at least two moving joints apart, each with bodies, except those in
/// contact at the zero configuration (clamped into the limits) and those the samples show
/// never come within `never_near` of each other or always touch.
SelfCollisionPairs SampleSelfCollisionPairs(const RobotModel& robot,
                                            const std::vector<RobotBody>& bodies,
                                            const SelfCollisionSampling& sampling = {});

/// \brief The link pairs (indices into robot.links()) the default self-collision check covers:
/// SampleSelfCollisionPairs over the URDF's bodies, sampled on first use and kept with the
/// geometry (RobotGeometry::derived; copies share them). Thread-safe.
const std::vector<std::pair<int, int>>& SampledSelfPairs(const RobotModel& robot,
                                                         const RobotGeometry& geometry);

}  // namespace manipopt
