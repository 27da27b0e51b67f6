// A MoveIt SRDF (semantic robot description): its planning groups, named states and the link
// pairs it exempts from the self-collision check (docs/own_robot.md, "From a MoveIt config").
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace manipopt {

struct SrdfGroup {
  std::string name;
  int line = 0;
  std::vector<std::pair<std::string, std::string>> chains;  ///< (base_link, tip_link)
  std::vector<std::string> joints, links, subgroups;
};

/// A `<group_state>`: joint values by joint name.
struct SrdfState {
  std::string name, group;
  int line = 0;
  std::vector<std::pair<std::string, double>> values;
};

/// A `<disable_collisions link1 link2 reason>`.
struct SrdfDisabledPair {
  std::string link1, link2, reason;
  int line = 0;
};

struct Srdf {
  std::string source;  ///< how errors name it (its path)
  std::string robot;   ///< <robot name>
  std::vector<SrdfGroup> groups;
  std::vector<SrdfState> states;
  std::vector<SrdfDisabledPair> disabled;

  /// Throws manipopt::Error naming the file and line for malformed XML, a missing attribute or
  /// a value that is not a number; an unknown reference (a group_state of no group) too.
  static Srdf FromFile(const std::string& path);
  static Srdf FromString(const std::string& xml, const std::string& source = "<string>");

  const SrdfGroup* Group(const std::string& name) const;  ///< null if none
  const SrdfState* State(const std::string& group, const std::string& name) const;
  /// True if the SRDF exempts the pair (in either order).
  bool Disabled(const std::string& a, const std::string& b) const;
};

/// \brief The base and tip links of `group` as one serial chain in the URDF `urdf_xml`: its
/// <chain>, or its joints (a link stands for its parent joint; subgroups are expanded) when
/// they follow one another from parent to child. Throws manipopt::Error naming the SRDF and the
/// group's line for an unknown group or one that is not a single serial chain.
std::pair<std::string, std::string> GroupChain(const Srdf& srdf, const std::string& group,
                                               const std::string& urdf_xml,
                                               const std::string& urdf_source);

}  // namespace manipopt
