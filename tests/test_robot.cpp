// RobotModel / LimitsProfile / share_dir: the shipped Panda model reads back Franka's published
// limits, and every bad URDF or profile gives its own clear message with exit code 3.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "throwkit/core/error.hpp"
#include "throwkit/robot/robot.hpp"

using throwkit::Error;
using throwkit::Exit;
using throwkit::LimitsProfile;
using throwkit::RobotModel;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;
const std::string kData = std::string(THROWKIT_TEST_DIR) + "/data/";
const std::string kPanda = kShare + "/robots/panda.urdf";

RobotModel load_panda() { return RobotModel::load(kPanda, "panda_link0", "panda_grasptarget"); }

// Runs f, expects a throwkit::Error with exit 3 whose message contains every one of `parts`.
void expect_bad_input(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input) << e.what();
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "multi-line message: " << msg;
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
    return;
  }
  ADD_FAILURE() << "no throwkit::Error thrown";
}

// sha256sum(1) of a file: an implementation independent of ours.
std::string sha256sum(const std::string& path) {
  FILE* p = popen(("sha256sum '" + path + "'").c_str(), "r");
  if (p == nullptr) return "";
  char buf[65] = {0};
  const size_t n = fread(buf, 1, 64, p);
  pclose(p);
  return std::string(buf, n);
}

}  // namespace

TEST(RobotModel, PandaChainAndPublishedLimits) {
  const RobotModel m = load_panda();
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.chain().getNrOfJoints(), 7u);
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double vel[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(m.joint_names()[i], "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(m.limits().q_min[i], lo[i]) << i;
    EXPECT_EQ(m.limits().q_max[i], hi[i]) << i;
    EXPECT_EQ(m.limits().dq_max[i], vel[i]) << i;
  }
  EXPECT_EQ(m.base_link(), "panda_link0");
  EXPECT_EQ(m.tip_link(), "panda_grasptarget");
  EXPECT_EQ(m.urdf_path(), kPanda);
}

TEST(RobotModel, Sha256MatchesSha256sum) {
  const RobotModel m = load_panda();
  const std::string ref = sha256sum(kPanda);
  ASSERT_EQ(ref.size(), 64u) << "sha256sum unavailable";
  EXPECT_EQ(m.urdf_sha256(), ref);
}

TEST(RobotModel, ShorterChainFromSameUrdf) {
  // Flange only: the fingers (prismatic) and the hand are not on this chain either way.
  const RobotModel m = RobotModel::load(kPanda, "panda_link2", "panda_link8");
  EXPECT_EQ(m.dof(), 5);
  EXPECT_EQ(m.joint_names().front(), "panda_joint3");
  EXPECT_EQ(m.limits().q_min[1], -3.0718);
}

TEST(RobotModel, LimitedContinuousJointAccepted) {
  const RobotModel m = RobotModel::load(kData + "twisted_chain.ok.urdf", "world", "tip");
  ASSERT_EQ(m.dof(), 3);
  EXPECT_EQ(m.joint_names()[1], "j2");
  EXPECT_EQ(m.limits().q_min[1], -3.0);
  EXPECT_EQ(m.limits().q_max[1], 3.0);
  EXPECT_EQ(m.limits().dq_max[1], 2.5);
}

TEST(RobotModel, MissingFile) {
  expect_bad_input([] { RobotModel::load(kData + "no_such.urdf", "a", "b"); },
                   {"no_such.urdf", "cannot open URDF", "No such file"});
}

TEST(RobotModel, MalformedUrdf) {
  expect_bad_input([] { RobotModel::load(kData + "malformed.bad.urdf", "a", "b"); },
                   {"malformed.bad.urdf: ", "not a valid URDF"});
}

TEST(RobotModel, UnknownLink) {
  expect_bad_input([] { RobotModel::load(kPanda, "panda_link0", "panda_gripper_tip"); },
                   {"panda.urdf: ", "unknown link 'panda_gripper_tip'"});
  expect_bad_input([] { RobotModel::load(kPanda, "world", "panda_link8"); }, {"unknown link 'world'"});
}

TEST(RobotModel, TipNotBelowBase) {
  expect_bad_input([] { RobotModel::load(kPanda, "panda_link3", "panda_link1"); },
                   {"tip link 'panda_link1' is not below base link 'panda_link3'"});
  expect_bad_input([] { RobotModel::load(kPanda, "panda_link3", "panda_link3"); }, {"same link"});
}

TEST(RobotModel, NonRevoluteJointInChain) {
  expect_bad_input([] { RobotModel::load(kData + "prismatic_in_chain.bad.urdf", "base", "tip"); },
                   {"joint 'j_slide' is prismatic", "only revolute and fixed"});
  // The fingers are prismatic: asking for a chain through one must fail the same way.
  expect_bad_input([] { RobotModel::load(kPanda, "panda_link0", "panda_leftfinger"); },
                   {"joint 'panda_finger_joint1' is prismatic"});
}

TEST(RobotModel, MissingLimit) {
  expect_bad_input([] { RobotModel::load(kData + "missing_limit.bad.urdf", "base", "l1"); },
                   {"missing_limit.bad.urdf: ", "missing joint limit", "j_nolimit"});
}

TEST(RobotModel, ZeroVelocityLimit) {
  expect_bad_input([] { RobotModel::load(kData + "zero_velocity.bad.urdf", "base", "l1"); },
                   {"bad joint limit: joint 'j_slow'", "velocity limit > 0"});
}

TEST(RobotModel, UnboundedContinuousJoint) {
  expect_bad_input([] { RobotModel::load(kData + "continuous_unbounded.bad.urdf", "base", "l1"); },
                   {"bad joint limit: joint 'j_spin' (continuous)", "lower < upper"});
}

TEST(RobotModel, NoMovableJoint) {
  expect_bad_input([] { RobotModel::load(kPanda, "panda_link8", "panda_grasptarget"); },
                   {"no revolute joint between 'panda_link8' and 'panda_grasptarget'"});
}

// The nesting scan before parsing (issue 28): markup that is no element (comments, CDATA,
// declarations, quoted '>' and '/>' in attributes, empty elements) does not count; 256 levels are
// read, 257 refused before TinyXML recurses into them.
TEST(RobotModel, NestingBoundsBeforeParsing) {
  std::FILE* in = std::fopen(kPanda.c_str(), "rb");
  ASSERT_NE(in, nullptr);
  std::string panda;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, in)) > 0;) panda.append(buf, n);
  std::fclose(in);
  const auto with = [&](const std::string& name, const std::string& inside) {
    std::string text = panda;
    text.insert(text.rfind("</robot>"), inside);
    const std::string path = testing::TempDir() + name;
    std::FILE* out = std::fopen(path.c_str(), "wb");
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
    return path;
  };
  const auto repeat = [](const std::string& s, int n) {
    std::string r;
    for (int i = 0; i < n; ++i) r += s;
    return r;
  };
  // <robot> is level 1: 254 more and the empty elements <y/> are 256 in all
  const std::string ok = with("nest_ok.urdf", "<!DOCTYPE x [<!ENTITY e '<a>'>]>" + repeat("<x a='>' b=\"/>\">", 254) +
                                                  "<!--" + repeat("<c>", 1000) + "--><![CDATA[" + repeat("<d>", 1000) +
                                                  "]]><?pi <e> ?>" + repeat("<y/>", 1000) + repeat("</x>", 254));
  EXPECT_EQ(RobotModel::load(ok, "panda_link0", "panda_grasptarget").dof(), 7);
  const std::string deep = with("nest_deep.urdf", repeat("<x>", 256) + repeat("</x>", 256));
  expect_bad_input([&] { RobotModel::load(deep, "panda_link0", "panda_grasptarget"); },
                   {"nest_deep.urdf: XML elements nested more than 256 deep"});
  std::remove(ok.c_str());
  std::remove(deep.c_str());
}

TEST(LimitsProfile, PandaPublishedValues) {
  const LimitsProfile p = LimitsProfile::load(kShare + "/robots/panda.limits");
  const double acc[7] = {15, 7.5, 10, 12.5, 15, 20, 20};
  const double jerk[7] = {7500, 3750, 5000, 6250, 7500, 10000, 10000};
  ASSERT_EQ(p.ddq_max.size(), 7);
  ASSERT_EQ(p.dddq_max.size(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(p.ddq_max[i], acc[i]) << i;
    EXPECT_EQ(p.dddq_max[i], jerk[i]) << i;
  }
  EXPECT_EQ(p.cart_speed_max, 1.7);
  EXPECT_EQ(p.cart_accel_max, 13.0);
  EXPECT_EQ(p.cart_rot_speed_max, 2.5);
  EXPECT_EQ(p.cart_jerk_max, 6500.0);
  EXPECT_EQ(p.cart_rot_accel_max, 25.0);
  EXPECT_EQ(p.cart_rot_jerk_max, 12500.0);
  EXPECT_EQ(p.base_link, "panda_link0");
  EXPECT_EQ(p.tip_link, "panda_grasptarget");
  // The profile's default chain loads.
  EXPECT_EQ(RobotModel::load(kPanda, p.base_link, p.tip_link).dof(), p.ddq_max.size());
}

TEST(LimitsProfile, Errors) {
  expect_bad_input([] { LimitsProfile::load(kData + "no_such.limits"); }, {"no_such.limits: ", "cannot open"});
  expect_bad_input([] { LimitsProfile::load(kData + "unknown_key.bad.limits"); },
                   {"unknown_key.bad.limits: line 4: ", "unknown key 'cartesian_sped_max'"});
  expect_bad_input([] { LimitsProfile::load(kData + "bad_number.bad.limits"); },
                   {"bad_number.bad.limits: line 3: ", "joint_jerk_max", "'6250x' is not a finite number"});
  expect_bad_input([] { LimitsProfile::load(kData + "wrong_count.bad.limits"); },
                   {"wrong_count.bad.limits: line 4: ", "6 values, but line 2 has 7"});
  expect_bad_input([] { LimitsProfile::load(kData + "missing_equals.bad.limits"); },
                   {"line 1: ", "expected 'key = value'"});
  expect_bad_input([] { LimitsProfile::load(kData + "nonpositive.bad.limits"); }, {"line 1: ", "must be > 0"});
}

TEST(ShareDir, EnvironmentWinsElseSourceTree) {
  const char* old = std::getenv("THROWKIT_SHARE");
  const std::string saved = old ? old : "";
  setenv("THROWKIT_SHARE", "/tmp/elsewhere", 1);
  EXPECT_EQ(throwkit::share_dir(), "/tmp/elsewhere");
  EXPECT_EQ(throwkit::default_robot_urdf(), "/tmp/elsewhere/robots/panda.urdf");
  EXPECT_EQ(throwkit::default_limits_profile(), "/tmp/elsewhere/robots/panda.limits");
  unsetenv("THROWKIT_SHARE");
  // The test binary is in the build tree (no ../share/throwkit): the source share/ is used.
  EXPECT_EQ(throwkit::share_dir(), kShare);
  EXPECT_EQ(load_panda().dof(), RobotModel::load(throwkit::default_robot_urdf(), "panda_link0",
                                                 "panda_grasptarget").dof());
  if (old) setenv("THROWKIT_SHARE", saved.c_str(), 1);
}

// FR3: Franka's position limits (franka_description robots/fr3/joint_limits.yaml) and its
// constant planning velocity limits; the chain is fr3_link0 -> fr3_hand_tcp from the profile.
TEST(RobotModel, Fr3ChainAndPublishedLimits) {
  const LimitsProfile p = LimitsProfile::load(kShare + "/robots/fr3.limits");
  EXPECT_EQ(p.base_link, "fr3_link0");
  EXPECT_EQ(p.tip_link, "fr3_hand_tcp");
  const RobotModel m = RobotModel::load(kShare + "/robots/fr3.urdf", p.base_link, p.tip_link);
  ASSERT_EQ(m.dof(), 7);
  const double lo[7] = {-2.7437, -1.7837, -2.9007, -3.0421, -2.8065, 0.5445, -3.0159};
  const double hi[7] = {2.7437, 1.7837, 2.9007, -0.1518, 2.8065, 4.5169, 3.0159};
  const double vel[7] = {2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(m.joint_names()[i], "fr3_joint" + std::to_string(i + 1));
    EXPECT_EQ(m.limits().q_min[i], lo[i]) << i;
    EXPECT_EQ(m.limits().q_max[i], hi[i]) << i;
    EXPECT_EQ(m.limits().dq_max[i], vel[i]) << i;
  }
  ASSERT_EQ(p.ddq_max.size(), 7);
  ASSERT_EQ(p.dddq_max.size(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(p.ddq_max[i], 10.0) << i;
    EXPECT_EQ(p.dddq_max[i], 5000.0) << i;
  }
  EXPECT_EQ(p.cart_speed_max, 3.0);
  EXPECT_EQ(p.cart_accel_max, 9.0);
  EXPECT_EQ(p.cart_rot_speed_max, 2.5);
}

TEST(ShareDir, ResolveShippedRobotNames) {
  const char* old = std::getenv("THROWKIT_SHARE");
  const std::string saved = old ? old : "";
  unsetenv("THROWKIT_SHARE");
  using throwkit::resolve_limits;
  using throwkit::resolve_robot;
  EXPECT_EQ(resolve_robot("panda"), kShare + "/robots/panda.urdf");
  EXPECT_EQ(resolve_robot("fr3"), kShare + "/robots/fr3.urdf");
  EXPECT_EQ(resolve_limits("panda"), kShare + "/robots/panda.limits");
  EXPECT_EQ(resolve_limits("fr3"), kShare + "/robots/fr3.limits");
  // Paths, unknown names and "" are unchanged.
  EXPECT_EQ(resolve_robot("fr3.urdf"), "fr3.urdf");
  EXPECT_EQ(resolve_robot("./fr3"), "./fr3");
  EXPECT_EQ(resolve_robot("/tmp/x/panda.urdf"), "/tmp/x/panda.urdf");
  EXPECT_EQ(resolve_robot("robots/fr3"), "robots/fr3");
  EXPECT_EQ(resolve_robot("ur5"), "ur5");
  EXPECT_EQ(resolve_limits("no_such_robot"), "no_such_robot");
  EXPECT_EQ(resolve_robot(""), "");
  EXPECT_EQ(throwkit::shipped_robots(), (std::vector<std::string>{"fr3", "panda"}));
  EXPECT_EQ(resolve_limits(""), "");
  // A name resolves against THROWKIT_SHARE when that is set, and only if the file is there.
  setenv("THROWKIT_SHARE", (kShare + "/../share").c_str(), 1);
  EXPECT_EQ(resolve_robot("fr3"), kShare + "/../share/robots/fr3.urdf");
  setenv("THROWKIT_SHARE", (kData + "no_such_share").c_str(), 1);
  EXPECT_EQ(resolve_robot("panda"), "panda");
  unsetenv("THROWKIT_SHARE");
  // The resolved names load.
  const LimitsProfile p = LimitsProfile::load(resolve_limits("fr3"));
  EXPECT_EQ(RobotModel::load(resolve_robot("fr3"), p.base_link, p.tip_link).dof(), 7);
  if (old) setenv("THROWKIT_SHARE", saved.c_str(), 1);
}
