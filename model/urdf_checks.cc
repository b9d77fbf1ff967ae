#include "model/urdf_checks.h"

#include "model/input_file.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace eyehand::model {
namespace {

[[noreturn]] void fail(const std::string& label, const std::string& what) {
  throw std::runtime_error(label + ": " + what);
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

struct JointInfo {
  std::string name, parent, child;
};

void check_meshes(const tinyxml2::XMLElement* link, const std::string& link_name,
                  const std::string& label) {
  for (const char* kind : {"visual", "collision"}) {
    for (auto* v = link->FirstChildElement(kind); v; v = v->NextSiblingElement(kind)) {
      const auto* geometry = v->FirstChildElement("geometry");
      if (!geometry) fail(label, "link '" + link_name + "': <" + kind + "> has no <geometry>");
      for (auto* g = geometry->FirstChildElement(); g; g = g->NextSiblingElement()) {
        const std::string shape = g->Name();
        if (shape == "mesh" && attribute(g, "filename").empty()) {
          fail(label, "link '" + link_name + "': <" + kind + "> <mesh> has no filename");
        }
        if (shape != "mesh" && shape != "box" && shape != "cylinder" && shape != "sphere") {
          fail(label, "link '" + link_name + "': <" + kind + "> has unknown geometry <" + shape +
                          ">");
        }
      }
    }
  }
}

// What a numeric attribute must hold: how many numbers, and which. urdfdom reads a
// malformed number as a silent default in several places, and drops the element (a
// link's inertial, visual or collision) whose number it cannot use, NaN included; here
// each is an error naming the element.
enum class Rule { kFinite, kNonNegative, kPositive };
struct NumericAttribute {
  int count;
  Rule rule;
};

const std::map<std::string, std::map<std::string, NumericAttribute>>& numeric_attributes() {
  using R = Rule;
  static const std::map<std::string, std::map<std::string, NumericAttribute>> table = {
      {"origin", {{"xyz", {3, R::kFinite}}, {"rpy", {3, R::kFinite}}}},
      {"axis", {{"xyz", {3, R::kFinite}}}},
      {"mass", {{"value", {1, R::kNonNegative}}}},
      {"inertia",
       {{"ixx", {1, R::kFinite}}, {"ixy", {1, R::kFinite}}, {"ixz", {1, R::kFinite}},
        {"iyy", {1, R::kFinite}}, {"iyz", {1, R::kFinite}}, {"izz", {1, R::kFinite}}}},
      {"limit",
       {{"lower", {1, R::kFinite}}, {"upper", {1, R::kFinite}}, {"effort", {1, R::kNonNegative}},
        {"velocity", {1, R::kNonNegative}}}},
      {"dynamics", {{"damping", {1, R::kNonNegative}}, {"friction", {1, R::kNonNegative}}}},
      {"box", {{"size", {3, R::kPositive}}}},
      {"cylinder", {{"radius", {1, R::kPositive}}, {"length", {1, R::kPositive}}}},
      {"sphere", {{"radius", {1, R::kPositive}}}},
      {"mesh", {{"scale", {3, R::kFinite}}}},
      {"color", {{"rgba", {4, R::kFinite}}}},
  };
  return table;
}

const char* rule_text(Rule rule) {
  switch (rule) {
    case Rule::kFinite: return "finite";
    case Rule::kNonNegative: return "finite and non-negative";
    case Rule::kPositive: return "finite and positive";
  }
  return "";
}

// "" when `text` holds `count` numbers obeying `rule`, else what is wrong.
std::string number_problem(const char* text, const NumericAttribute& expected) {
  int found = 0;
  bool obeys = true;
  const char* p = text;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    // from_chars, not strtod: a host program's comma-decimal locale must not make "0.5"
    // unreadable. It takes no sign '+', which URDF writers use now and then.
    if (*p == '+') ++p;
    const char* end = p;
    while (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r') ++end;
    double v = 0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc{} || r.ptr != end) {
      obeys = false, found = -1;
      break;
    }
    switch (expected.rule) {
      case Rule::kFinite: obeys = obeys && std::isfinite(v); break;
      case Rule::kNonNegative: obeys = obeys && std::isfinite(v) && v >= 0; break;
      case Rule::kPositive: obeys = obeys && std::isfinite(v) && v > 0; break;
    }
    p = end;
    ++found;
  }
  if (found != expected.count) {
    return expected.count == 1 ? std::string("is not a number") : "is not " + std::to_string(expected.count) + " numbers";
  }
  if (!obeys) return std::string("must be ") + (expected.count == 1 ? "" : "all ") + rule_text(expected.rule);
  return "";
}

// Element depth is bounded by tinyxml2 (TINYXML2_MAX_ELEMENT_DEPTH), so recursing here is too.
void check_numbers(const tinyxml2::XMLElement* e, const std::string& context, const std::string& label) {
  const auto& table = numeric_attributes();
  for (; e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    std::string here = context;
    if (name == "link" || name == "joint" || name == "material") here = name + " '" + attribute(e, "name") + "'";
    auto it = table.find(name);
    if (it != table.end()) {
      for (const auto& [attr, expected] : it->second) {
        const char* value = e->Attribute(attr.c_str());
        if (!value) continue;
        const std::string problem = number_problem(value, expected);
        if (!problem.empty()) {
          fail(label, here + ": <" + name + "> " + attr + "='" + quote_for_message(value) + "' " + problem);
        }
      }
    }
    check_numbers(e->FirstChildElement(), here, label);
  }
}

}  // namespace

UrdfOutline check_urdf_structure(const std::string& xml, const std::string& label) {
  UrdfOutline outline;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail(label, "malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                    doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot") {
    fail(label, std::string("root element is <") + (robot ? robot->Name() : "") +
                    ">, expected <robot>");
  }
  if (attribute(robot, "name").empty()) fail(label, "<robot> has no name attribute");
  check_numbers(robot->FirstChildElement(), "robot", label);

  std::set<std::string> links;
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = attribute(l, "name");
    if (name.empty()) fail(label, "<link> at line " + std::to_string(l->GetLineNum()) + " has no name");
    if (!links.insert(name).second) fail(label, "link '" + name + "': defined twice");
    outline.link_names.push_back(name);
    check_meshes(l, name, label);
  }
  if (links.empty()) fail(label, "<robot> has no <link>");
  if (links.size() > kMaxUrdfLinks) {
    fail(label, "<robot> has " + std::to_string(links.size()) + " links, more than the " + std::to_string(kMaxUrdfLinks) +
                    " a model may have");
  }

  static const std::set<std::string> kSupported = {"revolute", "continuous", "prismatic", "fixed"};
  static const std::set<std::string> kUnsupported = {"floating", "planar"};
  std::vector<JointInfo> joints;
  std::set<std::string> joint_names;
  std::map<std::string, std::string> parent_joint_of;  // child link -> joint
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    JointInfo info;
    info.name = attribute(j, "name");
    if (info.name.empty()) fail(label, "<joint> at line " + std::to_string(j->GetLineNum()) + " has no name");
    const std::string where = "joint '" + info.name + "'";
    if (!joint_names.insert(info.name).second) fail(label, where + ": defined twice");
    const std::string type = attribute(j, "type");
    if (type.empty()) fail(label, where + ": has no type attribute");
    if (kUnsupported.count(type)) fail(label, where + ": joint type '" + type + "' is not supported");
    if (!kSupported.count(type)) {
      fail(label, where + ": unknown joint type '" + type +
                      "' (expected revolute, continuous, prismatic or fixed)");
    }
    if (type == "revolute" || type == "prismatic") {
      const auto* limit = j->FirstChildElement("limit");
      if (!limit) fail(label, where + ": " + type + " joint has no <limit>");
      for (const char* a : {"effort", "velocity"}) {
        if (!limit->Attribute(a)) fail(label, where + ": <limit> has no " + a + " attribute");
      }
    }
    for (const char* end : {"parent", "child"}) {
      const auto* e = j->FirstChildElement(end);
      const std::string link = e ? attribute(e, "link") : "";
      if (link.empty()) fail(label, where + ": has no <" + end + " link=...>");
      if (!links.count(link)) fail(label, where + ": " + end + " link '" + link + "' does not exist");
      (std::string(end) == "parent" ? info.parent : info.child) = link;
    }
    if (info.parent == info.child) fail(label, where + ": link '" + info.child + "' is its own parent");
    auto [it, inserted] = parent_joint_of.emplace(info.child, info.name);
    if (!inserted) {
      fail(label, "link '" + info.child + "': is the child of two joints, '" + it->second +
                      "' and '" + info.name + "'");
    }
    joints.push_back(info);
    outline.joint_names.push_back(info.name);
  }

  // Walk up from every link until a link already known to reach the root; with one
  // parent per link, meeting a link of the walk itself is a cycle. Each link is walked
  // once, so a long chain costs its length, not its square.
  std::map<std::string, const JointInfo*> by_child;
  for (const auto& j : joints) by_child[j.child] = &j;
  std::map<std::string, int> walked;  // 1: on the current walk, 2: reaches a root
  for (const std::string& start : links) {
    std::vector<std::string> path;
    std::string link = start;
    for (;;) {
      const auto w = walked.find(link);
      if (w != walked.end() && w->second == 2) break;
      if (w != walked.end()) {
        std::string cycle;
        for (auto p = std::find(path.begin(), path.end(), link); p != path.end(); ++p) cycle += *p + " <- ";
        fail(label, "joint '" + by_child[link]->name + "': closes a cycle (" + quote_for_message(cycle + link, 400) + ")");
      }
      walked[link] = 1;
      path.push_back(link);
      const auto parent = by_child.find(link);
      if (parent == by_child.end()) break;
      link = parent->second->parent;
    }
    for (const auto& l : path) walked[l] = 2;
  }
  std::vector<std::string> roots;
  for (const std::string& l : links) {
    if (!by_child.count(l)) roots.push_back(l);
  }
  if (roots.size() > 1) {
    std::string names;
    for (const auto& r : roots) names += (names.empty() ? "'" : ", '") + r + "'";
    fail(label, "several root links (" + names + "): a URDF must be one tree");
  }
  return outline;
}

}  // namespace eyehand::model
