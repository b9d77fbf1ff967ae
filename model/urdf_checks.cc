#include "model/urdf_checks.h"

#include <tinyxml2.h>

#include <charconv>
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

// Numeric attributes and how many numbers each holds. urdfdom reads a malformed number
// as a silent default in several places; here it is an error naming the element.
const std::map<std::string, std::map<std::string, int>>& numeric_attributes() {
  static const std::map<std::string, std::map<std::string, int>> table = {
      {"origin", {{"xyz", 3}, {"rpy", 3}}},
      {"axis", {{"xyz", 3}}},
      {"mass", {{"value", 1}}},
      {"inertia", {{"ixx", 1}, {"ixy", 1}, {"ixz", 1}, {"iyy", 1}, {"iyz", 1}, {"izz", 1}}},
      {"limit", {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}}},
      {"dynamics", {{"damping", 1}, {"friction", 1}}},
      {"box", {{"size", 3}}},
      {"cylinder", {{"radius", 1}, {"length", 1}}},
      {"sphere", {{"radius", 1}}},
      {"mesh", {{"scale", 3}}},
      {"color", {{"rgba", 4}}},
  };
  return table;
}

bool holds_numbers(const char* text, int count) {
  int found = 0;
  const char* p = text;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    // from_chars, not strtod: a host program's comma-decimal locale must not make "0.5"
    // unreadable. It takes no sign '+', which URDF writers use now and then.
    if (*p == '+') ++p;
    const char* end = p;
    while (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r') ++end;
    double value = 0;
    const auto r = std::from_chars(p, end, value);
    if (r.ec != std::errc{} || r.ptr != end) return false;
    p = end;
    ++found;
  }
  return found == count;
}

void check_numbers(const tinyxml2::XMLElement* e, const std::string& context, const std::string& label) {
  const auto& table = numeric_attributes();
  for (; e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    std::string here = context;
    if (name == "link" || name == "joint" || name == "material") here = name + " '" + attribute(e, "name") + "'";
    auto it = table.find(name);
    if (it != table.end()) {
      for (const auto& [attr, count] : it->second) {
        const char* value = e->Attribute(attr.c_str());
        if (value && !holds_numbers(value, count)) {
          fail(label, here + ": <" + name + "> " + attr + "='" + value + "' is not " +
                          (count == 1 ? std::string("a number") : std::to_string(count) + " numbers"));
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

  // Walk up from every link; with one parent per link, revisiting a link is a cycle.
  std::map<std::string, const JointInfo*> by_child;
  for (const auto& j : joints) by_child[j.child] = &j;
  for (const std::string& start : links) {
    std::set<std::string> seen;
    std::string path;
    for (std::string link = start; by_child.count(link); link = by_child[link]->parent) {
      if (!seen.insert(link).second) {
        fail(label, "joint '" + by_child[link]->name + "': closes a cycle (" + path + link + ")");
      }
      path += link + " <- ";
    }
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
