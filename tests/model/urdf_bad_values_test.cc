// URDFs that used to crash the loader or lose elements without a word: a chain thousands
// of links long (a recursion per link), and numbers urdfdom drops the element for (NaN
// mass, NaN cylinder radius, NaN mesh scale).
#include "model/robot_model.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace eyehand::model {
namespace {

// `links` links in one serial chain of revolute joints, named in increasing order from
// the root: the order in which urdfdom's map frees the root last, so that freeing the
// root would free the chain one nested destructor per link.
std::string chain_urdf(int links) {
  std::string xml = "<robot name=\"chain\">\n";
  char name[32];
  for (int i = 0; i < links; ++i) {
    std::snprintf(name, sizeof name, "l%06d", i);
    xml += std::string("<link name=\"") + name +
           "\"><inertial><mass value=\"0.5\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>"
           "</inertial></link>\n";
  }
  for (int i = 1; i < links; ++i) {
    char parent[32], child[32];
    std::snprintf(parent, sizeof parent, "l%06d", i - 1);
    std::snprintf(child, sizeof child, "l%06d", i);
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
           child + "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 0 1\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

TEST(UrdfBadValues, ATenThousandLinkChainLoadsInSeconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const RobotModel model = parse_urdf(chain_urdf(10000), "/", "chain.urdf");
  // A deadline with a wide margin (the load takes well under it): the recursion of the
  // old converter overflowed the stack here, and its cycle check was quadratic.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
  ASSERT_EQ(model.links.size(), 10000u);
  ASSERT_EQ(model.joints.size(), 9999u);
  // Depth-first document order: link k is the chain's k-th, its parent joint the (k-1)-th.
  EXPECT_EQ(model.links[0].name, "l000000");
  EXPECT_EQ(model.links[9999].name, "l009999");
  EXPECT_EQ(model.links[9999].parent_joint, 9998);
  EXPECT_EQ(model.joints[9998].parent_link, 9998);
  EXPECT_EQ(model.joints[9998].child_link, 9999);
  double mass = 0;
  for (const auto& l : model.links) mass += l.inertial->mass;
  EXPECT_DOUBLE_EQ(mass, 5000.0);
}

std::string one_link(const std::string& body) {
  return "<robot name=\"r\"><link name=\"base\">" + body + "</link></robot>";
}

std::string refusal(const std::string& xml) {
  try {
    parse_urdf(xml, "/", "bad.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfBadValues, NumbersUrdfdomWouldDropTheElementForAreRefusedByElement) {
  const std::string inertia = "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>";
  EXPECT_EQ(refusal(one_link("<inertial><mass value=\"nan\"/>" + inertia + "</inertial>")),
            "bad.urdf: link 'base': <mass> value='nan' must be finite and non-negative");
  EXPECT_EQ(refusal(one_link("<collision><geometry><cylinder radius=\"nan\" length=\"1\"/></geometry></collision>")),
            "bad.urdf: link 'base': <cylinder> radius='nan' must be finite and positive");
  EXPECT_EQ(refusal(one_link("<visual><geometry><mesh filename=\"m.stl\" scale=\"nan 1 1\"/></geometry></visual>")),
            "bad.urdf: link 'base': <mesh> scale='nan 1 1' must be all finite");
  EXPECT_EQ(refusal(one_link("<visual><geometry><box size=\"1 -1 1\"/></geometry></visual>")),
            "bad.urdf: link 'base': <box> size='1 -1 1' must be all finite and positive");
  EXPECT_EQ(refusal(one_link("<inertial><mass value=\"1\"/><inertia ixx=\"inf\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
                             "</inertial>")),
            "bad.urdf: link 'base': <inertia> ixx='inf' must be finite");
  EXPECT_EQ(refusal(one_link("<visual><origin xyz=\"0 nan 0\"/><geometry><sphere radius=\"1\"/></geometry></visual>")),
            "bad.urdf: link 'base': <origin> xyz='0 nan 0' must be all finite");
  const std::string joint =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
      "<child link=\"b\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"-2\"/><dynamics damping=\"nan\"/></joint></robot>";
  EXPECT_EQ(refusal(joint), "bad.urdf: joint 'j': <limit> velocity='-2' must be finite and non-negative");
}

TEST(UrdfBadValues, ACycleInALongChainIsFoundAndNamed) {
  std::string xml = chain_urdf(2000);
  // Close the chain: the root's parent is the last link (no root remains).
  xml.replace(xml.rfind("</robot>"), 8,
              "<joint name=\"back\" type=\"fixed\"><parent link=\"l001999\"/><child link=\"l000000\"/></joint></robot>");
  const std::string why = refusal(xml);
  EXPECT_NE(why.find("closes a cycle"), std::string::npos) << why.substr(0, 300);
  EXPECT_LT(why.size(), 1000u) << "the cycle's path is cut in the message";
}

}  // namespace
}  // namespace eyehand::model
