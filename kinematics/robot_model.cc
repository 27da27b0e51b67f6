// Folds a URDF's base-to-tip chain into RobotModel (the links' geometry is read by
// robot_geometry.cc).
#include <manipopt/kinematics/robot_model.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/urdf_document.h>

namespace manipopt {
namespace {

// Physical magnitudes beside kMaxUrdfLength (docs/kinematics.md).
constexpr double kMaxAngle = 1e3;          // [rad]: revolute limits
constexpr double kMaxJointVelocity = 1e6;  // [rad/s or m/s]

struct Leaf {
  urdf::LinkConstSharedPtr link;
  urdf::LinkConstSharedPtr anchor;  // nearest ancestor reached by a moving joint (or the base)
  int fixed_steps = 0;              // fixed (or coupled) joints between anchor and leaf
  bool on_gripper = false;          // beyond a joint coupled through <mimic> (a finger)
};

// Leaves below `link`. urdfdom accepts some cyclic trees (a joint whose parent is its child):
// `visited` turns those into an error instead of endless recursion.
void CollectLeaves(const urdf::LinkConstSharedPtr& link, std::set<const urdf::Link*>* visited,
                   std::vector<Leaf>* leaves, const std::string& source) {
  if (!visited->insert(link.get()).second) {
    throw Error("the URDF's kinematic tree has a cycle through link '" + link->name + "'", source);
  }
  if (link->child_links.empty()) {
    Leaf leaf{link, link, 0, false};
    leaves->push_back(leaf);
    return;
  }
  for (const auto& child : link->child_links) CollectLeaves(child, visited, leaves, source);
}

// The default tip: the unique leaf below the base. Tool frames hung off the flange by fixed
// joints (e.g. the Panda's hand TCP) do not make the choice ambiguous: among leaves that share
// the same last moving link, the one fewest fixed joints away (the flange) is chosen.
urdf::LinkConstSharedPtr DefaultTip(const urdf::ModelInterface& urdf,
                                    const urdf::LinkConstSharedPtr& base_link,
                                    const std::string& source) {
  std::vector<Leaf> leaves;
  std::set<const urdf::Link*> visited;
  CollectLeaves(base_link, &visited, &leaves, source);
  // A gripper's fingers hang off the hand by joints coupled through <mimic>: they count as
  // fixed here, so that they do not make the tip ambiguous (they are held: HeldJoint).
  std::set<std::string> coupled;
  for (const auto& [name, joint] : urdf.joints_) {
    if (joint && joint->mimic) {
      coupled.insert(name);
      coupled.insert(joint->mimic->joint_name);
    }
  }
  for (Leaf& leaf : leaves) {
    while (leaf.anchor != base_link && leaf.anchor->parent_joint &&
           (leaf.anchor->parent_joint->type == urdf::Joint::FIXED ||
            coupled.count(leaf.anchor->parent_joint->name)) &&
           leaf.anchor->getParent()) {
      leaf.on_gripper = leaf.on_gripper || coupled.count(leaf.anchor->parent_joint->name) > 0;
      leaf.anchor = leaf.anchor->getParent();
      ++leaf.fixed_steps;
    }
  }
  // A finger is never the tip while another leaf (the TCP, the flange) could be.
  if (std::any_of(leaves.begin(), leaves.end(), [](const Leaf& l) { return !l.on_gripper; })) {
    leaves.erase(
        std::remove_if(leaves.begin(), leaves.end(), [](const Leaf& l) { return l.on_gripper; }),
        leaves.end());
  }
  bool one_anchor = true;
  const Leaf* nearest = &leaves.front();
  int nearest_count = 0;
  for (const Leaf& leaf : leaves) {
    one_anchor = one_anchor && leaf.anchor == leaves.front().anchor;
    if (leaf.fixed_steps < nearest->fixed_steps) {
      nearest = &leaf;
      nearest_count = 0;
    }
    if (leaf.fixed_steps == nearest->fixed_steps) ++nearest_count;
  }
  if (!one_anchor || nearest_count != 1) {
    std::string names;
    for (const Leaf& leaf : leaves) names += (names.empty() ? "" : ", ") + leaf.link->name;
    throw Error("the tip link is ambiguous (leaf links: " + names + "); give it explicitly", source,
                "tip");
  }
  return nearest->link;
}

// The links from the base down to the tip (the walk goes up from the tip), each once.
std::vector<urdf::LinkConstSharedPtr> ChainFromBase(const std::string& xml,
                                                    const urdf::LinkConstSharedPtr& base_link,
                                                    const urdf::LinkConstSharedPtr& tip_link,
                                                    const std::string& source,
                                                    std::set<const urdf::Link*>* on_chain_out) {
  std::set<const urdf::Link*>& on_chain = *on_chain_out;
  std::vector<urdf::LinkConstSharedPtr> chain;  // base ... tip
  for (urdf::LinkConstSharedPtr link = tip_link; link; link = link->getParent()) {
    if (!on_chain.insert(link.get()).second) {
      throw Error("the URDF's kinematic tree has a cycle through link '" + link->name + "'", source,
                  "tip");
    }
    chain.insert(chain.begin(), link);
    if (link == base_link) break;
  }
  if (chain.front() != base_link) {
    throw Error(
        "tip link '" + tip_link->name + "' is not below base link '" + base_link->name + "'",
        source, "tip", LineOfElement(xml, "link", tip_link->name));
  }

  return chain;
}

// A moving joint of the chain, its type, axis and limits checked; `origin` is its pose after
// the previous moving joint.
Joint ReadJoint(const urdf::Joint& uj, const Eigen::Isometry3d& since_last_joint,
                const std::string& source, int line) {
  Joint joint;
  joint.name = uj.name;
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      joint.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.type = JointType::kPrismatic;
      break;
    case urdf::Joint::FLOATING:
      throw Error("floating joints are not supported on the chain", source, uj.name, line);
    case urdf::Joint::PLANAR:
      throw Error("planar joints are not supported on the chain", source, uj.name, line);
    default:
      throw Error("unknown joint type", source, uj.name, line);
  }
  joint.origin = since_last_joint;
  joint.axis << uj.axis.x, uj.axis.y, uj.axis.z;
  const double axis_norm = joint.axis.norm();
  if (!std::isfinite(axis_norm) || axis_norm < 1e-9) {
    throw Error("joint axis must be a finite non-zero vector", source, uj.name, line);
  }
  joint.axis /= axis_norm;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  joint.lower = -kInf;
  joint.upper = kInf;
  joint.max_velocity = kInf;
  if (uj.limits) {
    const double velocity = uj.limits->velocity;
    if (!std::isfinite(velocity) || velocity <= 0.0 || velocity > kMaxJointVelocity) {
      throw Error("joint velocity limit must be a positive number of at most 1e6", source, uj.name,
                  line);
    }
    joint.max_velocity = velocity;
    if (joint.has_position_limits()) {
      joint.lower = uj.limits->lower;
      joint.upper = uj.limits->upper;
      const double bound = joint.is_revolute() ? kMaxAngle : kMaxUrdfLength;
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper ||
          std::abs(joint.lower) > bound || std::abs(joint.upper) > bound) {
        throw Error(
            "joint position limits must be finite with lower <= upper, within ±1e3 "
            "(rad or m)",
            source, uj.name, line);
      }
    }
  } else if (joint.has_position_limits()) {
    throw Error("revolute and prismatic joints need a <limit> element", source, uj.name, line);
  }
  return joint;
}

// Where a movable joint off the chain is held: the position given (robot.fixed_joints), else
// its zero, or the limit nearest zero.
double HeldPosition(const urdf::Joint& joint,
                    const std::vector<std::pair<std::string, double>>& given, bool* was_given) {
  for (const auto& [name, position] : given) {
    if (name == joint.name) {
      *was_given = true;
      return position;
    }
  }
  *was_given = false;
  if (!joint.limits || joint.type == urdf::Joint::CONTINUOUS) return 0.0;
  return std::clamp(0.0, joint.limits->lower, std::max(joint.limits->lower, joint.limits->upper));
}

// The motion of a held joint off the chain (a mimic follows the joint it mimics), recorded in
// *held.
Eigen::Isometry3d HeldMotion(const urdf::ModelInterface& urdf, const urdf::JointSharedPtr& uj,
                             const std::vector<std::pair<std::string, double>>& given,
                             const std::string& source, int line, HeldJoint* held_out) {
  HeldJoint& held = *held_out;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const urdf::Joint* source_joint = uj.get();
  double scale = 1.0, shift = 0.0;
  if (uj->mimic) {  // a mimic finger follows the joint it mimics, held at its position
    const urdf::JointConstSharedPtr mimicked = urdf.getJoint(uj->mimic->joint_name);
    if (mimicked) source_joint = mimicked.get();
    scale = uj->mimic->multiplier;
    shift = uj->mimic->offset;
  }
  held.position = scale * HeldPosition(*source_joint, given, &held.given) + shift;
  if (uj->mimic) held.given = false;
  if (!std::isfinite(held.position)) held.position = 0.0;
  const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
  if (uj->type == urdf::Joint::REVOLUTE || uj->type == urdf::Joint::CONTINUOUS) {
    if (axis.norm() < 1e-9) {
      throw Error("joint axis must be a finite non-zero vector", source, uj->name, line);
    }
    motion.linear() = Eigen::AngleAxisd(held.position, axis.normalized()).toRotationMatrix();
  } else if (uj->type == urdf::Joint::PRISMATIC) {
    if (axis.norm() < 1e-9) {
      throw Error("joint axis must be a finite non-zero vector", source, uj->name, line);
    }
    motion.translation() = held.position * axis.normalized();
  }  // floating and planar joints off the chain are held at their origin
  return motion;
}

// Every joint robot.fixed_joints names is a movable joint off the chain, held within its limits.
void CheckGivenHeldJoints(const urdf::ModelInterface& urdf,
                          const std::vector<std::pair<std::string, double>>& given,
                          const std::vector<HeldJoint>& held_joints,
                          const urdf::LinkConstSharedPtr& base_link,
                          const urdf::LinkConstSharedPtr& tip_link, const std::string& source) {
  for (const std::pair<std::string, double>& entry : given) {
    const std::string& name = entry.first;
    const double position = entry.second;
    const auto held = std::find_if(held_joints.begin(), held_joints.end(),
                                   [&](const HeldJoint& h) { return h.name == name; });
    const urdf::JointConstSharedPtr joint = urdf.getJoint(name);
    if (held == held_joints.end() || !held->given) {
      throw Error("'" + name + "' is not a movable joint off the chain from '" + base_link->name +
                      "' to '" + tip_link->name + "'" +
                      (joint && joint->mimic
                           ? " (it mimics '" + joint->mimic->joint_name + "': give that one)"
                           : ""),
                  source, "fixed_joints");
    }
    if (joint->limits && joint->type != urdf::Joint::CONTINUOUS &&
        !(position >= joint->limits->lower && position <= joint->limits->upper)) {
      throw Error("'" + name + "' held at " + std::to_string(position) + ", outside its limits [" +
                      std::to_string(joint->limits->lower) + ", " +
                      std::to_string(joint->limits->upper) + "]",
                  source, "fixed_joints");
    }
  }
}

}  // namespace

RobotModel RobotModel::FromUrdfFile(const std::string& path, const std::string& base,
                                    const std::string& tip, const HeldPositions& held_positions) {
  return FromUrdfString(ReadTextFile(path, "URDF"), base, tip, path, held_positions);
}

RobotModel RobotModel::FromUrdfString(const std::string& xml, const std::string& base,
                                      const std::string& tip, const std::string& source,
                                      const HeldPositions& held_positions) {
  const UrdfDocument document(xml, source);
  const urdf::ModelInterface* urdf = &document.model();

  // Base link.
  urdf::LinkConstSharedPtr base_link = urdf->getRoot();
  if (!base.empty()) {
    base_link = urdf->getLink(base);
    if (!base_link) throw Error("no link named '" + base + "' in the URDF", source, "base");
  }

  // Tip link: given, or the default (DefaultTip).
  urdf::LinkConstSharedPtr tip_link;
  if (!tip.empty()) {
    tip_link = urdf->getLink(tip);
    if (!tip_link) throw Error("no link named '" + tip + "' in the URDF", source, "tip");
  } else {
    tip_link = DefaultTip(*urdf, base_link, source);
  }

  std::set<const urdf::Link*> on_chain;
  const std::vector<urdf::LinkConstSharedPtr> chain =
      ChainFromBase(xml, base_link, tip_link, source, &on_chain);

  RobotModel model;
  model.name_ = urdf->getName();
  auto add_link = [&model](const urdf::Link& link, int joint, const Eigen::Isometry3d& offset) {
    model.links_.push_back(Link{link.name, joint, offset});
  };
  add_link(*base_link, -1, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d since_last_joint = Eigen::Isometry3d::Identity();
  for (size_t i = 1; i < chain.size(); ++i) {
    const urdf::JointConstSharedPtr& uj = chain[i]->parent_joint;
    const int line = LineOfElement(xml, "joint", uj->name);
    const Eigen::Isometry3d origin = ToIsometry(uj->parent_to_joint_origin_transform);
    if (!IsPhysical(origin)) {
      throw Error("joint origin must be finite, at most 1e3 m from the parent frame", source,
                  uj->name, line);
    }
    if (uj->mimic) {
      throw Error("mimic joints are not supported on the chain", source, uj->name, line);
    }
    since_last_joint = since_last_joint * origin;
    if (uj->type == urdf::Joint::FIXED) {
      add_link(*chain[i], model.num_joints() - 1, since_last_joint);
      continue;
    }
    const Joint joint = ReadJoint(*uj, since_last_joint, source, line);
    if (model.num_joints() == kMaxJoints) {
      throw Error("the chain has more than " + std::to_string(kMaxJoints) + " moving joints",
                  source, uj->name, line);
    }
    model.joints_.push_back(joint);
    since_last_joint = Eigen::Isometry3d::Identity();
    add_link(*chain[i], model.num_joints() - 1, since_last_joint);
  }
  if (model.joints_.empty()) {
    throw Error(
        "the chain from '" + base_link->name + "' to '" + tip_link->name + "' has no moving joint",
        source, "tip");
  }
  model.tip_index_ = static_cast<int>(model.links_.size()) - 1;

  // Links off the chain (a hand beyond the tip, fingers, a camera mount) move with the chain
  // link they hang from; movable joints among them are held (HeldJoint).
  const HeldPositions& given = held_positions;
  std::set<const urdf::Link*> placed(on_chain);
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> parents;  // (link, index in links_)
  for (size_t i = 0; i < chain.size(); ++i) parents.emplace_back(chain[i], static_cast<int>(i));
  for (size_t p = 0; p < parents.size(); ++p) {
    const urdf::Link& parent = *parents[p].first;
    const Link carried_by = model.links_[parents[p].second];
    for (const urdf::JointSharedPtr& uj : parent.child_joints) {
      if (!uj) continue;
      const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
      if (!child || on_chain.count(child.get())) continue;
      if (!placed.insert(child.get()).second) {
        throw Error("the URDF's kinematic tree has a cycle through link '" + child->name + "'",
                    source);
      }
      const int line = LineOfElement(xml, "joint", uj->name);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (uj->type != urdf::Joint::FIXED) {
        HeldJoint held;
        held.name = uj->name;
        motion = HeldMotion(*urdf, uj, given, source, line, &held);
        model.held_joints_.push_back(held);
      }
      const Eigen::Isometry3d offset =
          carried_by.offset * ToIsometry(uj->parent_to_joint_origin_transform) * motion;
      if (!IsPhysical(offset)) {
        throw Error("joint origin must be finite, at most 1e3 m from the parent frame", source,
                    uj->name, line);
      }
      add_link(*child, carried_by.joint, offset);
      model.links_.back().on_chain = false;
      parents.emplace_back(child, static_cast<int>(model.links_.size()) - 1);
    }
  }
  CheckGivenHeldJoints(*urdf, given, model.held_joints_, base_link, tip_link, source);
  return model;
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  for (const Joint& joint : joints_) names.push_back(joint.name);
  return names;
}

int RobotModel::LinkIndex(const std::string& link_name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

bool RobotModel::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_joints()) return false;
  constexpr double kTolerance = 1e-12;
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= joints_[i].lower - kTolerance && q[i] <= joints_[i].upper + kTolerance)) {
      return false;
    }
  }
  return true;
}

}  // namespace manipopt
