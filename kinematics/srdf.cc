// SRDF reading with tinyxml2, and a group's serial chain from the URDF's joints.
#include <manipopt/kinematics/srdf.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>

#include <tinyxml2.h>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/urdf_document.h>

namespace manipopt {
namespace {

using tinyxml2::XMLElement;

std::string Attribute(const XMLElement& e, const char* name, const std::string& source) {
  const char* value = e.Attribute(name);
  if (!value || !*value) {
    throw Error(std::string("<") + e.Name() + "> needs a " + name + " attribute", source, "",
                e.GetLineNum());
  }
  return value;
}

double Number(const XMLElement& e, const char* name, const std::string& source) {
  const std::string text = Attribute(e, name, source);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
    throw Error(std::string("<") + e.Name() + "> " + name + " '" + text + "' is not a number",
                source, "", e.GetLineNum());
  }
  return value;
}

SrdfGroup ReadGroup(const XMLElement& g, const std::string& source) {
  SrdfGroup group;
  group.name = Attribute(g, "name", source);
  group.line = g.GetLineNum();
  for (const XMLElement* e = g.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    if (kind == "chain") {
      group.chains.emplace_back(Attribute(*e, "base_link", source),
                                Attribute(*e, "tip_link", source));
    } else if (kind == "joint") {
      group.joints.push_back(Attribute(*e, "name", source));
    } else if (kind == "link") {
      group.links.push_back(Attribute(*e, "name", source));
    } else if (kind == "group") {
      group.subgroups.push_back(Attribute(*e, "name", source));
    } else {
      throw Error("<group> '" + group.name + "' holds an unknown element <" + kind + ">", source,
                  "", e->GetLineNum());
    }
  }
  return group;
}

}  // namespace

Srdf Srdf::FromFile(const std::string& path) {
  return FromString(ReadTextFile(path, "SRDF"), path);
}

Srdf Srdf::FromString(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(std::string("invalid SRDF: ") + (document.ErrorStr() ? document.ErrorStr() : "?"),
                source, "", document.ErrorLineNum());
  }
  const XMLElement* root = document.FirstChildElement("robot");
  if (!root) throw Error("an SRDF has a <robot> root element", source);
  Srdf srdf;
  srdf.source = source;
  srdf.robot = root->Attribute("name") ? root->Attribute("name") : "";
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    if (kind == "group") {
      srdf.groups.push_back(ReadGroup(*e, source));
    } else if (kind == "group_state") {
      SrdfState state;
      state.name = Attribute(*e, "name", source);
      state.group = Attribute(*e, "group", source);
      state.line = e->GetLineNum();
      for (const XMLElement* j = e->FirstChildElement("joint"); j;
           j = j->NextSiblingElement("joint")) {
        state.values.emplace_back(Attribute(*j, "name", source), Number(*j, "value", source));
      }
      srdf.states.push_back(state);
    } else if (kind == "disable_collisions") {
      srdf.disabled.push_back({Attribute(*e, "link1", source), Attribute(*e, "link2", source),
                               e->Attribute("reason") ? e->Attribute("reason") : "",
                               e->GetLineNum()});
    }
    // virtual_joint, end_effector, passive_joint and the rest say nothing the planner uses.
  }
  std::set<std::string> names;
  for (const SrdfGroup& g : srdf.groups) {
    if (!names.insert(g.name).second) {
      throw Error("a second <group> named '" + g.name + "'", source, "", g.line);
    }
  }
  for (const SrdfGroup& g : srdf.groups) {
    for (const std::string& sub : g.subgroups) {
      if (!names.count(sub)) {
        throw Error("<group> '" + g.name + "' names no group '" + sub + "'", source, "", g.line);
      }
    }
  }
  for (const SrdfState& s : srdf.states) {
    if (!names.count(s.group)) {
      throw Error("<group_state> '" + s.name + "' is of no group '" + s.group + "'", source, "",
                  s.line);
    }
  }
  return srdf;
}

const SrdfGroup* Srdf::Group(const std::string& name) const {
  for (const SrdfGroup& g : groups) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

const SrdfState* Srdf::State(const std::string& group, const std::string& name) const {
  for (const SrdfState& s : states) {
    if (s.group == group && s.name == name) return &s;
  }
  return nullptr;
}

bool Srdf::Disabled(const std::string& a, const std::string& b) const {
  for (const SrdfDisabledPair& p : disabled) {
    if ((p.link1 == a && p.link2 == b) || (p.link1 == b && p.link2 == a)) return true;
  }
  return false;
}

std::pair<std::string, std::string> GroupChain(const Srdf& srdf, const std::string& name,
                                               const std::string& urdf_xml,
                                               const std::string& urdf_source) {
  const SrdfGroup* group = srdf.Group(name);
  if (!group) {
    std::string known;
    for (const SrdfGroup& g : srdf.groups) known += (known.empty() ? "" : ", ") + g.name;
    throw Error("no group '" + name + "' (groups: " + (known.empty() ? "none" : known) + ")",
                srdf.source);
  }
  auto refuse = [&](const std::string& why) {
    throw Error("group '" + name + "' is not one serial chain: " + why, srdf.source, "",
                group->line);
  };
  // Its chains and joints, subgroups expanded (each group once).
  std::vector<std::pair<std::string, std::string>> chains;
  std::vector<std::string> joints, links;
  std::set<std::string> seen;
  std::function<void(const SrdfGroup&)> gather = [&](const SrdfGroup& g) {
    if (!seen.insert(g.name).second) return;
    chains.insert(chains.end(), g.chains.begin(), g.chains.end());
    joints.insert(joints.end(), g.joints.begin(), g.joints.end());
    links.insert(links.end(), g.links.begin(), g.links.end());
    for (const std::string& sub : g.subgroups) gather(*srdf.Group(sub));
  };
  gather(*group);
  if (!chains.empty()) {
    if (chains.size() > 1 || !joints.empty() || !links.empty()) {
      refuse("it has more than one <chain>, or a chain beside joints or links");
    }
    return chains.front();
  }
  // Joints (and links, by their parent joints) in the URDF, ordered parent to child.
  const UrdfDocument urdf(urdf_xml, urdf_source);
  for (const std::string& link : links) {
    const auto l = urdf.model().getLink(link);
    if (!l) refuse("the URDF has no link '" + link + "'");
    if (!l->parent_joint) refuse("link '" + link + "' is the URDF's root (no parent joint)");
    joints.push_back(l->parent_joint->name);
  }
  if (joints.empty()) refuse("it has no chain, joints or links");
  std::map<std::string, std::string> child_of_parent;  // parent link -> child link
  std::set<std::string> children;
  for (const std::string& j : std::set<std::string>(joints.begin(), joints.end())) {
    const auto joint = urdf.model().getJoint(j);
    if (!joint) refuse("the URDF has no joint '" + j + "'");
    if (!child_of_parent.emplace(joint->parent_link_name, joint->child_link_name).second) {
      refuse("two of its joints leave link '" + joint->parent_link_name + "'");
    }
    children.insert(joint->child_link_name);
  }
  std::string base;
  for (const auto& [parent, child] : child_of_parent) {
    if (!children.count(parent)) {
      if (!base.empty()) refuse("its joints form more than one chain");
      base = parent;
    }
  }
  if (base.empty()) refuse("its joints form a loop");
  std::string tip = base;
  for (size_t k = 0; k < child_of_parent.size(); ++k) {
    const auto next = child_of_parent.find(tip);
    if (next == child_of_parent.end()) refuse("its joints do not follow one another");
    tip = next->second;
  }
  return {base, tip};
}

}  // namespace manipopt
