// An estimate of a robot's largest manipulability index, the m_max of the log-manipulability
// factor when the config says `m_max: auto`.
#pragma once

#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// \brief max m over the joint limits (±π for unlimited joints): the best of 256 seeded random
/// samples, refined by projected gradient ascent from the best 4. Deterministic; about 1 ms
/// for a 6- or 7-joint arm. Memoised in the process per row selection and kinematic model, keyed
/// bit for bit on every joint origin, axis, type and limit and the tip offset.
double EstimateMaxManipulability(const RobotModel& model, ManipulabilityRows rows);

}  // namespace manipopt
