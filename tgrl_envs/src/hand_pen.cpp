#include "tgrl_envs/hand_pen.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "random_bits.hpp"

namespace tgrl::envs {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSettleSteps = 10;     // zero-action control steps before the episode starts
constexpr int kMaxResamples = 20;    // initial poses tried before giving up
constexpr double kVelClip = 10.0;    // clip of velocities in the observation (rad/s, or units)
constexpr double kPenPosUnit = 0.02; // m: pen position offsets in the teacher observation
constexpr double kPenVelUnit = 0.1;  // m/s: pen linear velocity in the teacher observation

double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng), u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

Eigen::Quaterniond to_eigen(const std::array<double, 4>& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}
std::array<double, 4> from_eigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
// The pen's symmetry axis (`axis`, in its body frame) in the world, for the body orientation q:
// what the reward compares (axis_distance) and what axis_features observes.
Eigen::Vector3d world_axis(const std::array<double, 4>& q, const std::array<double, 3>& axis) {
  return to_eigen(q) * Eigen::Vector3d(axis[0], axis[1], axis[2]).normalized();
}

}  // namespace

HandPenConfig HandPenConfig::from(ConfigReader& r) {
  HandPenConfig c;
  c.urdf = r.get_string("urdf", c.urdf);
  c.max_steps = static_cast<int>(r.get_int("max_steps", c.max_steps, 1, 100000));
  c.substeps = static_cast<int>(r.get_int("substeps", c.substeps, 1, 1000));
  c.timestep = r.get_double("timestep", c.timestep, 1e-5, 0.1);
  c.goal_max_angle = r.get_double("goal_max_angle", c.goal_max_angle, 0.0, kPi);
  c.success_threshold = r.get_double("success_threshold", c.success_threshold, 1e-6, kPi);
  const std::string t = r.get_enum("touch", "log", {"raw", "log", "boolean"});
  c.touch = t == "raw" ? Touch::Raw : t == "log" ? Touch::Log : Touch::Boolean;
  c.relative_actions = r.get_enum("action_mode", "absolute", {"absolute", "relative"}) == "relative";
  c.velocities = r.get_bool("velocities", c.velocities);
  c.prev_action = r.get_bool("prev_action", c.prev_action);
  c.student_goal = r.get_bool("student_goal", c.student_goal);
  c.position_noise = r.get_double("position_noise", c.position_noise, 0.0, 0.05);
  c.drop_height = r.get_double("drop_height", c.drop_height, 0.001, 1.0);
  c.drop_penalty = r.get_double("drop_penalty", c.drop_penalty, 0.0, 1e6);
  c.privileged = r.get_enum("observe", "student", {"student", "privileged"}) == "privileged";
  c.axis_features = r.get_bool("axis_features", c.axis_features);
  return c;
}

HandPen::HandPen(HandPenConfig cfg) : cfg_(std::move(cfg)) {
  HandModelConfig mc;
  mc.urdf_path = cfg_.urdf;
  mc.timestep = cfg_.timestep;
  hand_ = HandModel::load(mc);
  const mjModel* m = hand_->model();
  d_ = mj_makeData(m);
  if (!d_) throw std::runtime_error("hand_pen: mj_makeData failed");
  const int nj = static_cast<int>(hand_->joints().size());
  const int na = static_cast<int>(hand_->actuators().size());
  student_size_ = static_cast<int>(hand_->touch_names().size()) + nj + (cfg_.velocities ? nj : 0) +
                  (cfg_.prev_action ? na : 0) + (cfg_.student_goal ? 4 : 0);
  prev_action_.assign(na, 0.0f);
  // The pen's symmetry axis in its body frame: the axis (local z) of its first capsule/cylinder.
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != hand_->pen_body()) continue;
    if (m->geom_type[g] != mjGEOM_CAPSULE && m->geom_type[g] != mjGEOM_CYLINDER) continue;
    const mjtNum* gq = m->geom_quat + 4 * g;
    const Eigen::Vector3d ax = Eigen::Quaterniond(gq[0], gq[1], gq[2], gq[3]).normalized() * Eigen::Vector3d::UnitZ();
    pen_axis_ = {ax.x(), ax.y(), ax.z()};
    break;
  }
}

HandPen::~HandPen() {
  if (d_) mj_deleteData(d_);
}

ActionSpec HandPen::action_spec() const {
  ActionSpec a;
  a.kind = ActionSpec::Kind::Box;
  a.n = static_cast<int64_t>(hand_->actuators().size());
  a.low.assign(a.n, -1.0f);
  a.high.assign(a.n, 1.0f);
  return a;
}

double HandPen::axis_distance(const std::array<double, 4>& q_a, const std::array<double, 4>& q_b,
                              const std::array<double, 3>& axis) {
  const Eigen::Vector3d a = world_axis(q_a, axis), b = world_axis(q_b, axis);
  // atan2 of |a x b| and a.b is accurate near 0 and pi, unlike acos.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::array<double, 4> HandPen::pen_quat() const {
  const mjtNum* q = d_->qpos + hand_->pen_qpos_adr() + 3;
  return {q[0], q[1], q[2], q[3]};
}

bool HandPen::pen_on_palm() const {
  const mjModel* m = hand_->model();
  const mjtNum* p = d_->qpos + hand_->pen_qpos_adr();
  if (p[2] < start_z_ - 0.02) return false;
  // Touching some hand geom (not the floor).
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const int other = b1 == hand_->pen_body() ? b2 : b2 == hand_->pen_body() ? b1 : -1;
    if (other > 0) return true;  // body 0 is the world (floor)
  }
  return false;
}

void HandPen::apply_and_simulate(const Vec& action) {
  const mjModel* m = hand_->model();
  for (int i = 0; i < m->nu; ++i) {
    const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
    double center = 0.5 * (lo + hi);
    if (cfg_.relative_actions) {
      const int id = m->actuator_trnid[2 * i];
      center = m->actuator_trntype[i] == mjTRN_TENDON ? d_->ten_length[id] : d_->qpos[m->jnt_qposadr[id]];
    }
    d_->ctrl[i] = std::clamp(center + static_cast<double>(action[i]) * 0.5 * (hi - lo), lo, hi);
  }
  for (int k = 0; k < cfg_.substeps; ++k) mj_step(m, d_);
}

Observation HandPen::reset(uint64_t seed) {
  rng_.seed(seed);
  const mjModel* m = hand_->model();
  const auto& init = hand_->pen_initial_pose();
  const Vec zero(hand_->actuators().size(), 0.0f);
  bool ok = false;
  for (int attempt = 0; attempt < kMaxResamples && !ok; ++attempt) {
    mj_resetData(m, d_);
    // Start at the model's home pose (the zero-action targets, the wrist's static sag
    // included), so settling does not swing the fingers through the pen.
    const auto& home = hand_->home_qpos();
    std::copy(home.begin(), home.end(), d_->qpos);
    mjtNum* p = d_->qpos + hand_->pen_qpos_adr();
    p[0] = init[0] + uniform(rng_, -cfg_.position_noise, cfg_.position_noise);
    p[1] = init[1] + uniform(rng_, -cfg_.position_noise, cfg_.position_noise);
    for (int k = 2; k < 7; ++k) p[k] = init[k];
    start_z_ = init[2];
    mj_forward(m, d_);
    for (int s = 0; s < kSettleSteps; ++s) apply_and_simulate(zero);
    ok = pen_on_palm();
  }
  if (!ok) throw std::runtime_error("hand_pen: the pen does not come to rest on the palm (model problem)");
  // Goal: the initial orientation rotated by a uniform angle about a uniform random axis.
  Eigen::Vector3d axis(standard_normal(rng_), standard_normal(rng_), standard_normal(rng_));
  if (axis.norm() < 1e-9) axis = Eigen::Vector3d::UnitX();
  const double angle = uniform(rng_, -cfg_.goal_max_angle, cfg_.goal_max_angle);
  const Eigen::Quaterniond qg = to_eigen({init[3], init[4], init[5], init[6]}) *
                                Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
  goal_ = from_eigen(qg.normalized());
  if (hand_->goal_mocap() >= 0) {
    mjtNum* mq = d_->mocap_quat + 4 * hand_->goal_mocap();
    for (int k = 0; k < 4; ++k) mq[k] = goal_[k];
    mj_forward(m, d_);
  }
  std::fill(prev_action_.begin(), prev_action_.end(), 0.0f);
  steps_ = 0;
  started_ = true;
  done_ = dropped_ = false;
  final_distance_ = distance();
  return observe();
}

StepResult HandPen::step(const Vec& action) {
  if (!started_) throw std::logic_error("hand_pen: step() before reset()");
  if (done_) throw std::logic_error("hand_pen: step() after the episode ended; call reset()");
  const size_t na = hand_->actuators().size();
  if (action.size() != na)
    throw InvalidInput("hand_pen: an action has " + std::to_string(na) + " values, got " + std::to_string(action.size()));
  for (size_t i = 0; i < na; ++i) {
    if (!std::isfinite(action[i])) throw InvalidInput("hand_pen: action[" + std::to_string(i) + "] is not finite");
    if (action[i] < -1.0f || action[i] > 1.0f)
      throw InvalidInput("hand_pen: action[" + std::to_string(i) + "] = " + std::to_string(action[i]) +
                         " is outside [-1, 1]");
  }
  apply_and_simulate(action);
  prev_action_ = action;
  ++steps_;
  const mjtNum* p = d_->qpos + hand_->pen_qpos_adr();
  bool finite = true;
  for (int k = 0; k < 7; ++k) finite = finite && std::isfinite(p[k]);
  StepResult r;
  const double dist = finite ? distance() : kPi;
  final_distance_ = dist;
  r.reward = -dist;
  dropped_ = !finite || p[2] < start_z_ - cfg_.drop_height;
  r.terminated = dropped_;
  if (dropped_) r.reward -= cfg_.drop_penalty;
  r.truncated = !r.terminated && steps_ >= cfg_.max_steps;
  r.success = !dropped_ && dist < cfg_.success_threshold;
  done_ = r.terminated || r.truncated;
  if (!finite) {  // a diverged simulation: report it as a drop and restart from a clean state
    mj_resetData(hand_->model(), d_);
    mj_forward(hand_->model(), d_);
  }
  r.obs = observe();
  return r;
}

std::vector<std::pair<std::string, double>> HandPen::episode_info() const {
  return {{"dropped", dropped_ ? 1.0 : 0.0}, {"final_distance", final_distance_}};
}

GoalSpace HandPen::goal_space() const {
  GoalSpace g;
  if (!cfg_.privileged || cfg_.axis_features) return g;
  const int64_t s = student_size_;
  g.size = 4;
  g.achieved_offset = s + 3;  // after the pen position (see observe())
  if (cfg_.student_goal) g.goal_offsets.push_back(s - 4);
  g.goal_offsets.push_back(s + kPrivilegedSize - 4);
  g.reward = [axis = pen_axis_](const float* achieved, const float* goal) {
    return -axis_distance({achieved[0], achieved[1], achieved[2], achieved[3]}, {goal[0], goal[1], goal[2], goal[3]},
                          axis);
  };
  return g;
}

Vec HandPen::student_obs() const {
  Vec o;
  o.reserve(student_size_);
  const int nt = static_cast<int>(hand_->touch_names().size());
  for (int i = 0; i < nt; ++i) {
    const double f = d_->sensordata[hand_->touch_adr() + i];
    switch (cfg_.touch) {
      case HandPenConfig::Touch::Raw: o.push_back(static_cast<float>(f)); break;
      case HandPenConfig::Touch::Log: o.push_back(static_cast<float>(std::log1p(std::max(0.0, f)))); break;
      case HandPenConfig::Touch::Boolean: o.push_back(f > 0.0 ? 1.0f : 0.0f); break;
    }
  }
  for (const auto& j : hand_->joints()) o.push_back(static_cast<float>(d_->qpos[j.qpos_adr]));
  if (cfg_.velocities)
    for (const auto& j : hand_->joints())
      o.push_back(static_cast<float>(std::clamp(d_->qvel[j.dof_adr], -kVelClip, kVelClip)));
  if (cfg_.prev_action) o.insert(o.end(), prev_action_.begin(), prev_action_.end());
  if (cfg_.student_goal)
    for (double g : goal_) o.push_back(static_cast<float>(g));
  return o;
}

Observation HandPen::observe() const {
  Observation ob;
  ob.student = student_obs();
  ob.teacher = ob.student;
  const mjtNum* p = d_->qpos + hand_->pen_qpos_adr();
  // Scaled so that what matters is of order 1 for a network: the position as the offset from
  // the pen's start in units of kPenPosUnit (a drop is -2.5 units), velocities in kPenVelUnit.
  const auto& init = hand_->pen_initial_pose();
  for (int k = 0; k < 3; ++k) ob.teacher.push_back(static_cast<float>((p[k] - init[k]) / kPenPosUnit));
  for (int k = 3; k < 7; ++k) ob.teacher.push_back(static_cast<float>(p[k]));
  const mjtNum* v = d_->qvel + hand_->pen_dof_adr();
  for (int k = 0; k < 3; ++k)
    ob.teacher.push_back(static_cast<float>(std::clamp(v[k] / kPenVelUnit, -kVelClip, kVelClip)));
  for (int k = 3; k < 6; ++k) ob.teacher.push_back(static_cast<float>(std::clamp(v[k], -kVelClip, kVelClip)));
  for (double g : goal_) ob.teacher.push_back(static_cast<float>(g));
  if (cfg_.axis_features) {
    const Eigen::Vector3d a = world_axis(pen_quat(), pen_axis_), b = world_axis(goal_, pen_axis_);
    const Eigen::Vector3d c = a.cross(b);
    for (const Eigen::Vector3d* v : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) ob.teacher.push_back(static_cast<float>((*v)[k]));
    ob.teacher.push_back(static_cast<float>(a.dot(b)));
  }
  if (cfg_.privileged) ob.student = ob.teacher;
  return ob;
}

}  // namespace tgrl::envs
