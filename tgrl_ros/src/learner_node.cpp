#include "tgrl_ros/learner_node.hpp"

#include <filesystem>

#include "run_setup.hpp"
#include "tgrl/PolicySnapshot.h"
#include "tgrl/TrainingStats.h"
#include "tgrl_core/checkpoint.hpp"
#include "tgrl_ros/convert.hpp"
#include "tgrl_ros/node_config.hpp"
#include "tgrl_ros/spin.hpp"

namespace tgrl_ros {

namespace fs = std::filesystem;

namespace {
constexpr const char* kLog = "learner";
double get_positive(const ros::NodeHandle& pnh, const std::string& name, double def) {
  double v = def;
  pnh.param(name, v, def);
  if (!(v > 0.0)) throw tgrl::ConfigError("rosparam " + pnh.resolveName(name) + ": must be > 0");
  return v;
}
int get_int_in(const ros::NodeHandle& pnh, const std::string& name, int def, int lo, int hi) {
  int v = def;
  pnh.param(name, v, def);
  if (v < lo || v > hi)
    throw tgrl::ConfigError("rosparam " + pnh.resolveName(name) + ": outside [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "]");
  return v;
}
}  // namespace

LearnerNode::LearnerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  NodeConfig cfg = load_node_config(pnh_, false, kLog);
  pnh_.param<std::string>("out", out_, "runs/ros_latest");
  out_ = fs::absolute(out_).lexically_normal().string();
  bool resume = false;
  pnh_.param("resume", resume, false);
  pnh_.param("in_process", in_process_, false);
  LinkOptions lo;
  lo.step_timeout = get_positive(pnh_, "step_timeout", 5.0);
  lo.reset_timeout = get_positive(pnh_, "reset_timeout", 10.0);
  lo.connect_timeout = get_positive(pnh_, "connect_timeout", 60.0);
  connect_timeout_ = lo.connect_timeout;
  wait_for_stats_subscribers_ = get_int_in(pnh_, "wait_for_stats_subscribers", 0, 0, 1000);
  pnh_.param("defer_labels", lo.defer_labels, true);  // false: wait for each step's label before stepping
  lo.poll_wait = get_poll_wait(pnh_, lo.poll_wait);
  std::vector<std::string> namespaces = get_string_list(pnh_, "namespaces");
  if (namespaces.empty()) {
    const int n = get_int_in(pnh_, "num_sims", 1, 1, 256);
    std::string prefix;
    pnh_.param<std::string>("ns_prefix", prefix, "sim");
    for (int i = 0; i < n; ++i) namespaces.push_back(prefix + std::to_string(i));
  }

  // The learner's own topics are advertised once the sim links (and their command topics) are up,
  // so a `rosbag record -e` that finds training_stats also finds the step stream; then
  // ~wait_for_stats_subscribers waits, still before the Trainer (and its wall clock) exists.
  auto advertise = [&] {
    stats_pub_ = nh_.advertise<tgrl::TrainingStats>("training_stats", 100);
    snapshot_pub_ = nh_.advertise<tgrl::PolicySnapshot>("policy_snapshot", 10, true);
    wait_for_stats_subscribers();
  };
  // The hooks run inside build_run below (the teacher hook first, and only if the config has a
  // teacher); everything they capture lives until then.
  auto make_links = [&](const tgrl::Env& local, bool need_teacher) {
    if (!links_.empty()) return;
    LinkOptions o = lo;
    o.need_teacher = need_teacher;
    for (const auto& ns : namespaces) links_.push_back(std::make_shared<SimLink>(ns, local, o));
    for (auto& l : links_) l->wait_connected();  // before the Trainer (and its wall clock) exists
    advertise();
  };
  tgrl::RunHooks hooks;
  if (!in_process_) {
    hooks.teacher = [&](const tgrl::Env& local) -> std::unique_ptr<tgrl::Teacher> {
      make_links(local, true);
      return std::make_unique<RosTeacher>(links_.front());
    };
    hooks.env = [&](const tgrl::Env& local) {
      make_links(local, false);
      return std::make_unique<RosEnv>(links_.front(), local);
    };
    hooks.collector_teacher = [&](size_t i, const tgrl::Env& local) -> std::unique_ptr<tgrl::Teacher> {
      make_links(local, true);
      return std::make_unique<RosTeacher>(links_.at(i));
    };
    hooks.collector_env = [&](size_t i, const tgrl::Env& local) {
      make_links(local, false);
      return std::make_unique<RosEnv>(links_.at(i), local);
    };
    // One collector (thread) per sim namespace.
    const YAML::Node file_value = cfg.root["train"]["collectors"];
    if (file_value.IsDefined() && !file_value.IsNull() && file_value.as<std::string>() != std::to_string(namespaces.size()))
      ROS_WARN_NAMED(kLog, "train.collectors=%s replaced by the number of sim namespaces (%zu)",
                     file_value.as<std::string>().c_str(), namespaces.size());
    tgrl::apply_override(cfg.root, "train.collectors=" + std::to_string(namespaces.size()));
    hooks.eval_env = [&](const tgrl::Env& local) {
      make_links(local, false);
      return std::make_unique<RosEnv>(links_.front(), local);
    };
  }
  if (in_process_) advertise();  // no links: before build_run constructs the Trainer
  tgrl::RunSetup run = tgrl::build_run(cfg.root, cfg.source, out_, hooks);
  env_name_ = cfg.root["env"]["name"].as<std::string>();  // validated by build_run
  run.trainer->log = [](const std::string& s) { ROS_INFO_NAMED(kLog, "%s", s.c_str()); };
  if (resume && fs::exists(run.trainer->checkpoint_path())) {
    run.trainer->load_checkpoint(run.trainer->checkpoint_path());
    ROS_INFO_NAMED(kLog, "resumed from %s at env step %ld", run.trainer->checkpoint_path().c_str(),
                   static_cast<long>(run.trainer->env_steps()));
  }
  tgrl::record_run_start(out_, run, ros::this_node::getName() + " (config " + cfg.source + ", " +
                                        (in_process_ ? "in-process" : "through the sim and teacher nodes") + ")");
  trainer_ = std::move(run.trainer);
  last_steps_ = trainer_->env_steps();
  last_wall_ = trainer_->wall_seconds();
  std::string ns_list;
  for (auto& l : links_) ns_list += " " + l->ns();
  ROS_INFO_NAMED(kLog, "%s, out %s%s%s", in_process_ ? "in-process" : "through ROS", out_.c_str(),
                 in_process_ ? "" : ", sims:", ns_list.c_str());
  if (links_.size() > 1)
    ROS_INFO_NAMED(kLog, "%zu sim namespaces collect in parallel threads; evaluation runs on %s", links_.size(),
                   links_.front()->ns().c_str());
}

void LearnerNode::publish_stats() {
  const auto& t = *trainer_;
  tgrl::TrainingStats m;
  m.header = make_header();
  m.env_steps = static_cast<uint64_t>(t.env_steps());
  m.episodes = static_cast<uint64_t>(t.episodes());
  m.iteration = static_cast<uint64_t>(t.iterations());
  m.updates = static_cast<uint64_t>(t.updates());
  m.dropped_episodes = static_cast<uint64_t>(t.dropped_episodes());
  m.wall_s = t.wall_seconds();
  const double dt = m.wall_s - last_wall_;
  m.env_steps_per_s = dt > 0 ? static_cast<double>(t.env_steps() - last_steps_) / dt : 0.0;
  last_steps_ = t.env_steps();
  last_wall_ = m.wall_s;
  m.train_success = t.train_success();
  m.train_return = t.train_return();
  m.aux_success = t.aux_success();
  m.aux_return = t.aux_return();
  if (const tgrl::EvalResult* ev = t.last_eval()) {
    m.evaluated = true;
    m.eval_success = ev->success_rate;
    m.eval_return = ev->mean_return;
  }
  m.coef = t.algorithm().coef();
  m.lagrange_lambda = t.algorithm().lambda();
  m.loss_q = m.loss_pi = std::nan("");
  for (const auto& kv : t.last_stats()) {
    if (kv.first == "loss_q") m.loss_q = kv.second;
    if (kv.first == "loss_pi") m.loss_pi = kv.second;
  }
  m.updates_per_s = t.updates_per_s();
  stats_pub_.publish(m);
}

void LearnerNode::publish_snapshot() {
  // The algorithm's whole state in the checkpoint format (section "algorithm"), which policy_node
  // loads with Algorithm::load_state. policy.pt (the student's weights) is already next to it:
  // this runs only after a checkpoint or Trainer::run(), and both have just written it.
  const std::string path = out_ + "/snapshot.tgrl";
  tgrl::write_checkpoint(path, {{"algorithm", trainer_->algorithm().save_state()}});
  tgrl::PolicySnapshot m;
  m.header = make_header();
  m.version = ++snapshot_version_;
  m.path = path;
  m.algorithm = trainer_->algorithm().name();
  m.env = env_name_;
  m.env_steps = static_cast<uint64_t>(trainer_->env_steps());
  snapshot_pub_.publish(m);
  ROS_INFO_NAMED(kLog, "policy snapshot %u at %ld env steps: %s", m.version, static_cast<long>(m.env_steps),
                 path.c_str());
}

void LearnerNode::wait_for_stats_subscribers() const {
  if (wait_for_stats_subscribers_ == 0) return;
  // training_stats is not latched (every message matters, not only the last), so a listener that
  // must see them all (a rostest, rosbag record) asks the learner to wait for it. roscpp counts a
  // subscriber once its connection is up, so nothing published after this is lost to it.
  if (!wait_for_subscribers(stats_pub_, static_cast<uint32_t>(wait_for_stats_subscribers_), connect_timeout_)) {
    if (!ros::ok()) return;  // shutting down: the hooks' links and run() stop on their own
    throw std::runtime_error(stats_pub_.getTopic() + ": " + std::to_string(stats_pub_.getNumSubscribers()) + " of " +
                             std::to_string(wait_for_stats_subscribers_) + " subscribers (~wait_for_stats_subscribers) after " +
                             std::to_string(connect_timeout_) + " s (~connect_timeout); nothing was started");
  }
  ROS_INFO_NAMED(kLog, "%s: %u subscriber(s) connected", stats_pub_.getTopic().c_str(), stats_pub_.getNumSubscribers());
}

int LearnerNode::run() {
  try {
    for (auto& l : links_) l->wait_connected();
    const ros::WallTime t0 = ros::WallTime::now();
    const int64_t s0 = trainer_->env_steps();
    bool more = true;
    while (ros::ok() && more) {
      more = trainer_->iterate();
      publish_stats();
      if (trainer_->checkpointed()) publish_snapshot();
    }
    if (!ros::ok()) {
      ROS_WARN_NAMED(kLog, "shutdown: stopping (resume from the last checkpoint with ~resume)");
      return 0;
    }
    trainer_->run();  // the budget is spent: final evaluation, policy.pt, final_eval.json, checkpoint
    publish_snapshot();
    const double wall = (ros::WallTime::now() - t0).toSec();
    ROS_INFO_NAMED(kLog, "done: %ld env steps in %.1f s (%.1f env steps/s including updates and evaluation)",
                   static_cast<long>(trainer_->env_steps() - s0), wall,
                   static_cast<double>(trainer_->env_steps() - s0) / wall);
    ros::WallDuration(0.5).sleep();  // let subscribers take the last messages
    return 0;
  } catch (const Shutdown&) {
    ROS_WARN_NAMED(kLog, "shutdown during an episode: stopping (resume from the last checkpoint)");
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED(kLog, "training failed: %s", e.what());
    return 1;
  }
}

}  // namespace tgrl_ros
