// Shadow Hand model: urdf/shadow_hand.urdf -> generated MJCF -> compiled mjModel.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "tgrl_envs/hand_model.hpp"

using tgrl::envs::HandModel;
using tgrl::envs::HandModelConfig;

namespace {

const std::string kUrdf = std::string(TGRL_SOURCE_DIR) + "/urdf/shadow_hand.urdf";

const std::vector<std::string> kJoints = {
    "rh_WRJ2", "rh_WRJ1", "rh_FFJ4", "rh_FFJ3", "rh_FFJ2", "rh_FFJ1", "rh_MFJ4", "rh_MFJ3",
    "rh_MFJ2", "rh_MFJ1", "rh_RFJ4", "rh_RFJ3", "rh_RFJ2", "rh_RFJ1", "rh_LFJ5", "rh_LFJ4",
    "rh_LFJ3", "rh_LFJ2", "rh_LFJ1", "rh_THJ5", "rh_THJ4", "rh_THJ3", "rh_THJ2", "rh_THJ1"};

std::unique_ptr<HandModel> load(bool touch = true) {
  HandModelConfig cfg;
  cfg.urdf_path = kUrdf;
  cfg.touch_sensors = touch;
  return HandModel::load(cfg);
}

struct Data {
  const mjModel* m;
  mjData* d;
  explicit Data(const mjModel* model) : m(model), d(mj_makeData(model)) {}
  ~Data() { mj_deleteData(d); }
  void home(const HandModel& h) {
    mj_resetData(m, d);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = h.home_qpos()[i];
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = h.home_ctrl()[i];
    mj_forward(m, d);
  }
};

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(HandModel, Compiles) {
  const auto h = load();
  ASSERT_NE(h->model(), nullptr);
  const mjModel* m = h->model();
  EXPECT_EQ(m->njnt, 25);  // 24 hand joints + the pen's free joint
  EXPECT_EQ(m->nu, 20);
  EXPECT_EQ(m->ntendon, 4);
  EXPECT_EQ(h->joints().size(), 24u);
  EXPECT_EQ(h->actuators().size(), 20u);
  EXPECT_NEAR(m->opt.timestep, 0.002, 1e-12);
  EXPECT_EQ(m->nmocap, 1);
  EXPECT_GE(h->pen_body(), 0);
  EXPECT_EQ(m->jnt_type[mj_name2id(m, mjOBJ_JOINT, "pen_joint")], mjJNT_FREE);
  // the forearm is fixed to the world
  EXPECT_EQ(m->body_jntnum[mj_name2id(m, mjOBJ_BODY, "rh_forearm")], 0);
  // the pen: capsule r 0.008, half-length 0.1, density 1000 (~0.042 kg), condim 4
  const int pen_geom = mj_name2id(m, mjOBJ_GEOM, "pen");
  EXPECT_EQ(m->geom_type[pen_geom], mjGEOM_CAPSULE);
  EXPECT_EQ(m->geom_condim[pen_geom], 4);
  EXPECT_NEAR(m->body_mass[h->pen_body()], 0.0423, 0.001);
  // the goal pen is visual only
  const int goal_geom = mj_name2id(m, mjOBJ_GEOM, "goal");
  EXPECT_EQ(m->geom_contype[goal_geom], 0);
  EXPECT_EQ(m->geom_conaffinity[goal_geom], 0);
  EXPECT_EQ(m->body_mocapid[m->geom_bodyid[goal_geom]], h->goal_mocap());
}

TEST(HandModel, JointsEqualTheUrdf) {
  const auto urdf = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(urdf) << kUrdf;
  const auto h = load();
  const mjModel* m = h->model();
  int revolute = 0;
  for (const auto& [name, j] : urdf->joints_) revolute += j->type == urdf::Joint::REVOLUTE;
  EXPECT_EQ(revolute, 24);
  ASSERT_EQ(h->joints().size(), kJoints.size());
  for (size_t i = 0; i < kJoints.size(); ++i) {
    const auto& hj = h->joints()[i];
    EXPECT_EQ(hj.name, kJoints[i]);
    const auto uj = urdf->getJoint(kJoints[i]);
    ASSERT_TRUE(uj) << kJoints[i];
    const int id = mj_name2id(m, mjOBJ_JOINT, kJoints[i].c_str());
    ASSERT_GE(id, 0) << kJoints[i];
    EXPECT_EQ(m->jnt_type[id], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[id]);
    EXPECT_NEAR(m->jnt_range[2 * id], uj->limits->lower, 1e-9) << kJoints[i];
    EXPECT_NEAR(m->jnt_range[2 * id + 1], uj->limits->upper, 1e-9) << kJoints[i];
    EXPECT_NEAR(hj.lower, uj->limits->lower, 1e-9);
    EXPECT_NEAR(hj.upper, uj->limits->upper, 1e-9);
    EXPECT_EQ(hj.qpos_adr, m->jnt_qposadr[id]);
    EXPECT_EQ(hj.dof_adr, m->jnt_dofadr[id]);
    const double n = std::sqrt(uj->axis.x * uj->axis.x + uj->axis.y * uj->axis.y +
                               uj->axis.z * uj->axis.z);
    EXPECT_NEAR(m->jnt_axis[3 * id], uj->axis.x / n, 1e-6) << kJoints[i];
    EXPECT_NEAR(m->jnt_axis[3 * id + 1], uj->axis.y / n, 1e-6) << kJoints[i];
    EXPECT_NEAR(m->jnt_axis[3 * id + 2], uj->axis.z / n, 1e-6) << kJoints[i];
    ASSERT_TRUE(uj->dynamics);
    EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[id]], uj->dynamics->damping, 1e-9);
    EXPECT_GT(m->dof_armature[m->jnt_dofadr[id]], 0);
    // the joint sits in the body of the URDF joint's child link
    EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[id]), uj->child_link_name.c_str());
  }
}

TEST(HandModel, ActuatorsInShadowOrder) {
  const auto h = load();
  const mjModel* m = h->model();
  const std::vector<std::string> names = {
      "rh_A_WRJ2", "rh_A_WRJ1", "rh_A_FFJ4", "rh_A_FFJ3", "rh_A_FFJ0", "rh_A_MFJ4", "rh_A_MFJ3",
      "rh_A_MFJ0", "rh_A_RFJ4", "rh_A_RFJ3", "rh_A_RFJ0", "rh_A_LFJ5", "rh_A_LFJ4", "rh_A_LFJ3",
      "rh_A_LFJ0", "rh_A_THJ5", "rh_A_THJ4", "rh_A_THJ3", "rh_A_THJ2", "rh_A_THJ1"};
  ASSERT_EQ(h->actuators().size(), names.size());
  for (size_t a = 0; a < names.size(); ++a) {
    EXPECT_EQ(h->actuators()[a].name, names[a]);
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_TRUE(m->actuator_forcelimited[a]);
    EXPECT_GT(m->actuator_gainprm[a * mjNGAIN], 0);  // kp
    const bool tendon = names[a].back() == '0';
    EXPECT_EQ(m->actuator_trntype[a], tendon ? mjTRN_TENDON : mjTRN_JOINT) << names[a];
    if (tendon) {
      EXPECT_NEAR(h->actuators()[a].ctrl_lower, 0.0, 1e-12);
      EXPECT_NEAR(h->actuators()[a].ctrl_upper, 3.1415, 1e-12);
      // the tendon is J1 + J2 of that finger
      const int t = m->actuator_trnid[2 * a];
      ASSERT_EQ(m->tendon_num[t], 2);
      std::set<std::string> js;
      for (int w = 0; w < 2; ++w) {
        EXPECT_DOUBLE_EQ(m->wrap_prm[m->tendon_adr[t] + w], 1.0);
        js.insert(mj_id2name(m, mjOBJ_JOINT, m->wrap_objid[m->tendon_adr[t] + w]));
      }
      const std::string f = "rh_" + names[a].substr(5, 3);  // rh_FFJ
      EXPECT_EQ(js, (std::set<std::string>{f + "1", f + "2"}));
    } else {
      const int j = m->actuator_trnid[2 * a];
      EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_JOINT, j)), "rh_" + names[a].substr(5));
      EXPECT_NEAR(h->actuators()[a].ctrl_lower, m->jnt_range[2 * j], 1e-12);
      EXPECT_NEAR(h->actuators()[a].ctrl_upper, m->jnt_range[2 * j + 1], 1e-12);
    }
  }
}

TEST(HandModel, NinetyTwoTouchSensors) {
  const auto h = load();
  const mjModel* m = h->model();
  ASSERT_EQ(h->touch_names().size(), 92u);
  std::set<std::string> unique(h->touch_names().begin(), h->touch_names().end());
  EXPECT_EQ(unique.size(), 92u);
  int palm = 0, prox = 0, mid = 0, dist = 0, thumb = 0;
  for (size_t i = 0; i < 92; ++i) {
    const int s = mj_name2id(m, mjOBJ_SENSOR, h->touch_names()[i].c_str());
    ASSERT_GE(s, 0);
    EXPECT_EQ(m->sensor_type[s], mjSENS_TOUCH);
    EXPECT_EQ(m->sensor_adr[s], h->touch_adr() + static_cast<int>(i));  // contiguous
    const std::string& n = h->touch_names()[i];
    EXPECT_EQ(n.rfind("rh_T_", 0), 0u) << n;
    if (n.find("palm") != std::string::npos || n.find("metacarpal") != std::string::npos) ++palm;
    else if (n.find("_th") != std::string::npos) ++thumb;
    else if (n.find("proximal") != std::string::npos) ++prox;
    else if (n.find("middle") != std::string::npos) ++mid;
    else if (n.find("distal") != std::string::npos) ++dist;
  }
  EXPECT_EQ(palm, 9);
  EXPECT_EQ(prox, 28);
  EXPECT_EQ(mid, 20);
  EXPECT_EQ(dist, 20);
  EXPECT_EQ(thumb, 15);
  EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "rh_T_ffproximal_front_0"), 0);
  // without touch: no sensors, same dynamics
  const auto bare = load(false);
  EXPECT_EQ(bare->touch_names().size(), 0u);
  EXPECT_EQ(bare->touch_adr(), -1);
  EXPECT_EQ(bare->model()->nsensor, 0);
  EXPECT_EQ(bare->model()->nv, m->nv);
}

// A mocap sphere pressed onto the front (palm side) of the first finger's distal segment reads
// positive on that one site and zero on the 91 others.
TEST(HandModel, ProbeOnOneSiteReadsOnlyThere) {
  const auto h = load();
  std::string xml = h->mjcf();
  const std::string probe =
      "    <body name=\"probe\" mocap=\"true\" pos=\"0 0 1\">\n"
      "      <geom name=\"probe\" type=\"sphere\" size=\"0.003\" rgba=\"1 0 0 1\"/>\n"
      "    </body>\n";
  const auto at = xml.rfind("  </worldbody>");
  ASSERT_NE(at, std::string::npos);
  xml.insert(at, probe);
  mjModel* m = tgrl::envs::compile_mjcf(xml);
  {
    Data data(m);
    mjData* d = data.d;
    data.home(*h);
    // pen out of the way (on the floor, far from the hand)
    const double far[7] = {0.5, 0.5, 0.05, 1, 0, 0, 0};
    for (int k = 0; k < 7; ++k) d->qpos[h->pen_qpos_adr() + k] = far[k];
    mj_forward(m, d);
    const int target = mj_name2id(m, mjOBJ_SENSOR, "rh_T_ffdistal_front_0");
    ASSERT_GE(target, 0);
    for (int i = 0; i < 92; ++i)
      ASSERT_NEAR(d->sensordata[h->touch_adr() + i], 0.0, 1e-9) << h->touch_names()[i];
    // a point on the distal capsule's surface inside front_0 (x > 0, front = -y, low z, away
    // from the tip sphere), in the body frame; the probe centre sits 0.5 mm inside along the
    // surface normal.
    const int body = mj_name2id(m, mjOBJ_BODY, "rh_ffdistal");
    const int cap = mj_name2id(m, mjOBJ_GEOM, "rh_ffdistal_c0");
    ASSERT_EQ(m->geom_type[cap], mjGEOM_CAPSULE);
    const double r = m->geom_size[3 * cap], x = 0.0045, y = -std::sqrt(r * r - x * x);
    const double nx = x / r, ny = y / r, pr = 0.003, depth = 0.0005;
    const double local[3] = {x + nx * (pr - depth), y + ny * (pr - depth),
                             m->geom_pos[3 * cap + 2] - 0.007};
    double world[3];
    mju_rotVecMat(world, local, d->xmat + 9 * body);
    for (int k = 0; k < 3; ++k) world[k] += d->xpos[3 * body + k];
    const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "probe")];
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mocap + k] = world[k];
    mj_forward(m, d);
    EXPECT_GT(d->sensordata[m->sensor_adr[target]], 0.01);
    for (int i = 0; i < 92; ++i)
      if (h->touch_adr() + i != m->sensor_adr[target])
        EXPECT_NEAR(d->sensordata[h->touch_adr() + i], 0.0, 1e-9) << h->touch_names()[i];
    // still pressed (the finger yields a little to its servo) after a few steps
    for (int s = 0; s < 5; ++s) mj_step(m, d);
    EXPECT_GT(d->sensordata[m->sensor_adr[target]], 0.0);
  }
  mj_deleteModel(m);
}

// Zero action (every actuator at the middle of its range) for 1 s from "home": the pen stays
// on the palm, at rest, and the J1+J2 tendon servo holds J1 + J2 near its target.
TEST(HandModel, PenRestsOnThePalm) {
  const auto h = load();
  const mjModel* m = h->model();
  Data data(m);
  mjData* d = data.d;
  data.home(*h);
  const double* p0 = d->qpos + h->pen_qpos_adr();
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(p0[k], h->pen_initial_pose()[k], 1e-12);
  const double start[3] = {p0[0], p0[1], p0[2]};
  for (int s = 0; s < 500; ++s) mj_step(m, d);
  const double* p = d->qpos + h->pen_qpos_adr();
  const double* v = d->qvel + h->pen_dof_adr();
  // in the palm box's frame: above its front face (-y) and inside its x-z footprint
  const int palm = mj_name2id(m, mjOBJ_GEOM, "rh_palm_c0");
  ASSERT_EQ(m->geom_type[palm], mjGEOM_BOX);
  double rel[3], local[3];
  for (int k = 0; k < 3; ++k) rel[k] = p[k] - d->geom_xpos[3 * palm + k];
  mju_mulMatTVec(local, d->geom_xmat + 9 * palm, rel, 3, 3);
  const double* half = m->geom_size + 3 * palm;
  EXPECT_LT(local[1], -half[1]) << "pen centre below the palm's surface";
  EXPECT_LT(std::abs(local[0]), half[0]);
  EXPECT_LT(std::abs(local[2]), half[2]);
  EXPECT_GT(p[2], d->xpos[3 * h->palm_body() + 2]);
  // palm faces up
  EXPECT_GT(-d->geom_xmat[9 * palm + 7], 0.98);  // world z of the box's -y axis
  // at rest, where it started
  EXPECT_LT(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 0.01);
  EXPECT_LT(std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]), 0.2);
  EXPECT_LT(std::hypot(p[0] - start[0], p[1] - start[1], p[2] - start[2]), 0.01);
  // the palm sensors feel it
  double palm_touch = 0;
  for (size_t i = 0; i < h->touch_names().size(); ++i)
    if (h->touch_names()[i].find("palm") != std::string::npos)
      palm_touch += d->sensordata[h->touch_adr() + i];
  EXPECT_GT(palm_touch, 0.05);
  // coupled joints: J1 + J2 near the tendon's target (pi/2 at zero action)
  const auto q = [&](const char* j) { return d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, j)]]; };
  EXPECT_NEAR(q("rh_FFJ1") + q("rh_FFJ2"), 3.1415 / 2, 0.1);
  EXPECT_NEAR(q("rh_FFJ1"), q("rh_FFJ2"), 0.1);
}

// Closing the fingers and thumb onto the pen: finger sensors feel it.
TEST(HandModel, FingersCanTouchThePen) {
  const auto h = load();
  const mjModel* m = h->model();
  Data data(m);
  mjData* d = data.d;
  data.home(*h);
  for (int a = 0; a < m->nu; ++a) {
    const std::string n = h->actuators()[a].name;
    if (n.find("J3") != std::string::npos || n.find("J0") != std::string::npos ||
        n == "rh_A_THJ4" || n == "rh_A_THJ1")
      d->ctrl[a] = h->actuators()[a].ctrl_upper;
  }
  const int pen_geom = mj_name2id(m, mjOBJ_GEOM, "pen");
  std::set<std::string> touched;
  for (int s = 0; s < 250; ++s) {
    mj_step(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const auto& con = d->contact[c];
      if (con.geom1 != pen_geom && con.geom2 != pen_geom) continue;
      const int other = con.geom1 == pen_geom ? con.geom2 : con.geom1;
      const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[other]);
      if (body.find("middle") != std::string::npos || body.find("distal") != std::string::npos)
        touched.insert(body);
    }
  }
  EXPECT_FALSE(touched.empty()) << "no finger middle/distal segment touched the pen";
}

TEST(HandModel, BadUrdfErrorNamesTheFile) {
  const std::string bad = write_temp("tgrl_bad_hand.urdf", "<robot name=\"x\"><link name=");
  HandModelConfig cfg;
  cfg.urdf_path = bad;
  try {
    HandModel::load(cfg);
    FAIL() << "no error for a broken URDF";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  cfg.urdf_path = ::testing::TempDir() + "no_such_hand.urdf";
  try {
    HandModel::load(cfg);
    FAIL() << "no error for a missing URDF";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_hand.urdf"), std::string::npos) << e.what();
  }
  // a valid URDF without the hand's joints
  const std::string other = write_temp(
      "tgrl_other.urdf", "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" "
                         "type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>");
  cfg.urdf_path = other;
  try {
    HandModel::load(cfg);
    FAIL() << "no error for a URDF without the hand's joints";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(other), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rh_WRJ2"), std::string::npos) << e.what();
  }
}

TEST(HandModel, MujocoErrorIsRaised) {
  try {
    mjModel* m = tgrl::envs::compile_mjcf("<mujoco><worldbody><bogus/></worldbody></mujoco>");
    mj_deleteModel(m);
    FAIL() << "no error for invalid MJCF";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos) << e.what();
  }
}

TEST(HandModel, DefaultUrdfPath) {
  unsetenv("TGRL_URDF");
  EXPECT_EQ(tgrl::envs::default_hand_urdf_path(), kUrdf);
  setenv("TGRL_URDF", "/tmp/elsewhere.urdf", 1);
  EXPECT_EQ(tgrl::envs::default_hand_urdf_path(), "/tmp/elsewhere.urdf");
  unsetenv("TGRL_URDF");
}

TEST(HandModel, GeneratedMjcfIsDeterministic) {
  HandModelConfig cfg;
  EXPECT_EQ(tgrl::envs::generate_hand_mjcf(kUrdf, cfg), load()->mjcf());
}
