// URDF input: accepted planar models and the documented rejections.
#include <gtest/gtest.h>

#include "fixtures.hpp"

using namespace rnsim;

namespace {

const char* kLink = R"(<link name="%s"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
  <inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/></inertial></link>)";

std::string link(const std::string& name) {
  std::string s = kLink;
  return s.replace(s.find("%s"), 2, name);
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& origin = R"(xyz="1 0 0" rpy="0 0 0")",
                  const std::string& axis = "0 0 1") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin " + origin + "/><axis xyz=\"" + axis +
         "\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"r\">" + link("base") + body + "</robot>"; }

// The message of the ModelError that loading @p xml throws ("" if none).
std::string errorOf(const std::string& xml, const UrdfOptions& opt = {}) {
  try {
    loadUrdfString(xml, "test.urdf", opt);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

void expectContains(const std::string& msg, const std::vector<std::string>& parts) {
  ASSERT_FALSE(msg.empty()) << "no error thrown";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

}  // namespace

TEST(Urdf, AcceptsRevolutePrismaticFixedAndNegativeAxis) {
  const std::string xml = robot(joint("j1", "revolute", "base", "l1") + link("l1") +
                                joint("j2", "prismatic", "l1", "l2", R"(xyz="1 0 0" rpy="0 0 0.5")", "1 0 0") + link("l2") +
                                joint("j3", "continuous", "l2", "l3", R"(xyz="1 0 0")", "0 0 -1") + link("l3") +
                                joint("jf", "fixed", "l3", "tool") + "<link name=\"tool\"/>");
  const Model m = loadUrdfString(xml, "test.urdf");
  EXPECT_EQ(m.nj(), 3);
  EXPECT_EQ(m.bodies[2].joint, JointType::Prismatic);
  EXPECT_EQ(m.bodies[3].axis_sign, -1.0);
  EXPECT_EQ(m.endEffector().name, "tool");
  EXPECT_EQ(m.endEffector().body, 3);
  EXPECT_EQ(m.endEffector().offset, Eigen::Vector2d(1, 0));
  UrdfOptions o;
  o.end_effector_link = "l2";
  o.end_effector_offset = Eigen::Vector2d(0.25, 0);
  const Model m2 = loadUrdfString(xml, "test.urdf", o);
  EXPECT_EQ(m2.endEffector().body, 2);
  EXPECT_EQ(m2.endEffector().offset, Eigen::Vector2d(0.25, 0));
}

TEST(Urdf, RejectsNonPlanarAndInvalidModels) {
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1", R"(xyz="1 0 0")", "0 1 0") + link("l1"))),
                 {"test.urdf", "joint 'j1'", "axis", "+-z"});
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1", R"(xyz="1 0 0.2")") + link("l1"))),
                 {"test.urdf", "joint 'j1'", "z = 0.2"});
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1", R"(xyz="1 0 0" rpy="0.1 0 0")") + link("l1"))),
                 {"joint 'j1'", "roll"});
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1") + "<link name=\"l1\"/>")),
                 {"link 'l1'", "missing <inertial>"});
  std::string zero = link("l1");
  zero.replace(zero.find("value=\"2\""), 9, "value=\"0\"");
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1") + zero)), {"link 'l1'", "mass must be > 0"});
  expectContains(errorOf(robot(joint("j1", "floating", "base", "l1") + link("l1"))), {"joint 'j1'", "floating"});
  expectContains(errorOf(robot(joint("j1", "planar", "base", "l1") + link("l1"))), {"joint 'j1'", "planar"});
  expectContains(errorOf(robot(joint("j1", "prismatic", "base", "l1", R"(xyz="1 0 0")", "0 0 1") + link("l1"))),
                 {"joint 'j1'", "prismatic axis"});
  // a loop: l2 gets two parents
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1") + link("l1") + joint("j2", "revolute", "l1", "l2") +
                               link("l2") + joint("j3", "revolute", "base", "l2"))),
                 {"test.urdf", "link 'l2'", "loop"});
  // a cycle with no root, and a joint from a link to itself: refused before urdfdom,
  // which leaks the model on them (the sanitizer build checks it)
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") + joint("j1", "revolute", "a", "b") +
                         joint("j2", "revolute", "b", "a") + "</robot>"),
                 {"test.urdf:3: the joints form a loop (", "a -> b -> a", "a URDF is a tree"});
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") + "\n" + joint("j1", "revolute", "b", "b") +
                         "</robot>"),
                 {"test.urdf:4: the joints form a loop (b -> b"});
  // as urdfdom reads a joint: its first <parent> and <child> (found by the fuzzer: a
  // second <parent> hid the self-loop a -> a), entities decoded, nested joints ignored
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") +
                         "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><x link=\"b\"/><parent link=\"b\"/>"
                         "<child link=\"a\"/><axis xyz=\"0 0 1\"/></joint></robot>"),
                 {"the joints form a loop (a -> a"});
  expectContains(errorOf("<robot name=\"r\">" + link("a&amp;b") + link("c") + joint("j1", "revolute", "a&#38;b", "c") +
                         joint("j2", "revolute", "c", "a&#x26;b") + "</robot>"),
                 {"the joints form a loop (", "a&b -> c -> a&b"});
  // TinyXML drops an unknown '&' ("b&" reads as "b"; found by the fuzzer)
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") + joint("j1", "revolute", "a", "b") +
                         joint("j2", "revolute", "b", "a&") + "</robot>"),
                 {"the joints form a loop (a -> b -> a"});
  // found by the fuzzer: stray "<<2 ...>" and "<  ... <![CDATA[ ...>" nodes (TinyXML reads
  // them as unknown nodes up to the first '>') hid loops; also unquoted attribute values
  // and a CDATA section with tags
  const std::string self_loop = joint("j2", "revolute", "b", "b");
  expectContains(errorOf("<<2 x><robot name=\"r\">" + link("a") + link("b") + joint("j1", "revolute", "a", "b") + self_loop +
                         "</robot>"),
                 {"link 'b' is the child of joints 'j1' and 'j2': a loop"});
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") + "<x><![CDATA[<y>]]></x><  u <![CDATA[ v>" +
                         "<joint name=\"j1\" type=\"revolute\"><parent link=a/><child link=a/><axis xyz=\"0 0 1\"/></joint>"
                         "</robot>"),
                 {"the joints form a loop (a -> a"});
  // without an encoding declaration TinyXML keeps the low byte of a character reference
  // ("&#353;" = U+0161 reads as "a"): the joints are read with TinyXML itself since
  expectContains(errorOf("<robot name=\"r\">" + link("a") + link("b") + joint("j1", "revolute", "a", "b") +
                         joint("j2", "revolute", "b", "&#353;") + "</robot>"),
                 {"the joints form a loop (a -> b -> a"});
  expectContains(errorOf("<robot name=\"r\"><link name=\"base\">"), {"test.urdf", "not a valid URDF"});
  UrdfOptions o;
  o.end_effector_link = "nope";
  expectContains(errorOf(robot(joint("j1", "revolute", "base", "l1") + link("l1")), o), {"end-effector link 'nope'"});
}

TEST(Urdf, MissingFile) {
  try {
    loadUrdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"), std::string::npos);
  }
}

// URDF <limit> is loaded into the model's joint limits (SI); continuous joints have no
// position limit; velocity and effort of 0 mean none.
TEST(Urdf, JointLimitsAreLoaded) {
  const Model m = loadUrdf(RNSIM_MODELS_DIR "/../tests/cli/cases/prismatic.urdf");
  const JointLimits& l = m.jointLimits(m.jointIndex("joint2"));
  EXPECT_EQ(l.lower, -1.0);
  EXPECT_EQ(l.upper, 1.0);
  EXPECT_EQ(l.velocity, 1.0);
  EXPECT_EQ(l.effort, 100.0);
  EXPECT_FALSE(m.jointLimits(m.jointIndex("joint1")).any());
  EXPECT_TRUE(std::isinf(m.jointLimits(m.jointIndex("joint3")).upper));
}
