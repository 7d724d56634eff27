#include "guided_common.hpp"

#include <cmath>
#include <sstream>

namespace tgrl {

void SacCommonConfig::read(ConfigReader& r) {
  gamma = r.get_double("gamma", gamma, 0.0, 1.0);
  tau = r.get_double("tau", tau, 0.0, 1.0);
  lr = r.get_double("lr", lr, 0.0, 1.0);
  entropy = r.get_double("entropy", entropy, 0.0, 100.0);
  epsilon = r.get_double("epsilon", epsilon, 0.0, 1.0);
  ce_clip = r.get_double("ce_clip", ce_clip, 0.0, 1000.0);
  grad_clip = r.get_double("grad_clip", grad_clip, 0.0, 1e9);
  soft_q = r.get_bool("soft_q", soft_q);
  imitation_gamma = r.get_double("imitation_gamma", gamma_i(), 0.0, 1.0);
  net = NetConfig::from(r.child("net"), net);
}

GuidanceControl::GuidanceControl(const Guidance& g) : g_(g), lagrange_(g.lagrange) {
  if (g_.kind == Guidance::Kind::Fixed) lagrange_.freeze(true);
}

double GuidanceControl::coef() const {
  switch (g_.kind) {
    case Guidance::Kind::Tgrl: return lagrange_.coef();
    case Guidance::Kind::Fixed: return g_.fixed_coef;
    case Guidance::Kind::TslRl:
    case Guidance::Kind::TslSupervised: return 1.0;  // imitation only
    default: return 0.0;
  }
}

double GuidanceControl::on_batch_estimate(double diff, double spread) {
  if (g_.lambda_per_update) return lagrange_.step(diff, spread);
  iter_diff_sum += diff;
  iter_spread_sum += spread;
  ++iter_count;
  return 0.0;
}

void GuidanceControl::set_estimate_returns(const std::vector<double>& main, const std::vector<double>& aux) {
  est_.clear();
  for (double r : main) est_.emplace_back(PolicyId::Main, r);
  for (double r : aux) est_.emplace_back(PolicyId::Aux, r);
}

void GuidanceControl::step_on_returns(const std::vector<std::pair<PolicyId, double>>& returns) {
  const int64_t steps = g_.lambda_per_update ? iter_count : 1;  // updates since the last iteration
  iter_count = 0;
  double sm = 0, sa = 0, s2 = 0, s1 = 0;
  int nm = 0, na = 0;
  for (const auto& [who, r] : returns) {
    (who == PolicyId::Aux ? (sa += r, ++na) : (sm += r, ++nm));
    s1 += r;
    s2 += r * r;
  }
  if (nm == 0 || na == 0) return;
  const double n = nm + na, mean = s1 / n, spread = std::sqrt(std::max(0.0, s2 / n - mean * mean));
  for (int64_t k = 0; k < steps; ++k) lagrange_.step(sm / nm - sa / na, spread);
}

void GuidanceControl::end_iteration(const std::vector<const Episode*>& collected) {
  if (g_.kind != Guidance::Kind::Tgrl) return;
  if (g_.estimator == Guidance::Estimator::MonteCarlo) {
    // Fresh rollouts of both policies: the episodes just collected (half pi, half pi_R).
    std::vector<std::pair<PolicyId, double>> returns;
    for (const Episode* e : collected) returns.emplace_back(e->policy, e->total_return());
    step_on_returns(returns);
  } else if (g_.estimator == Guidance::Estimator::Greedy) {
    step_on_returns(est_);  // none set (no rollouts this iteration): no step
    est_.clear();
  } else if (!g_.lambda_per_update && iter_count > 0) {
    lagrange_.step(iter_diff_sum / iter_count, iter_spread_sum / iter_count);
    iter_diff_sum = iter_spread_sum = 0;
    iter_count = 0;
  }
}

void GuidedNetworks::build(const ObsSpec& obs, const Guidance& g, const NetConfig& net, double lr, int64_t action_in,
                           int64_t pi_out, int64_t head_width, int64_t critic_extra, int64_t critic_groups) {
  pi = SeqNet(obs, action_in, pi_out, net);
  if (g.has_reward_critic()) {
    // heads: [soft Q^pi x2 (actors)] + for TGRL [task-only Q^pi x2, task-only Q^pi_R x2] (estimator)
    const int64_t out = (g.has_aux() ? 6 : 2) * head_width;
    q_r = SeqNet(obs, action_in, out, net, critic_extra, critic_groups);
    q_r_tgt = SeqNet(obs, action_in, out, net, critic_extra, critic_groups);
    hard_update(*q_r_tgt, *q_r);
    for (auto& p : q_r->parameters()) q_params.push_back(p);
  }
  if (g.has_imitation()) {
    q_i = SeqNet(obs, action_in, 2 * head_width, net, critic_extra, critic_groups);
    q_i_tgt = SeqNet(obs, action_in, 2 * head_width, net, critic_extra, critic_groups);
    hard_update(*q_i_tgt, *q_i);
    for (auto& p : q_i->parameters()) q_params.push_back(p);
  }
  if (g.has_aux()) {
    pi_aux = SeqNet(obs, action_in, pi_out, net);
    opt_aux = std::make_unique<torch::optim::Adam>(pi_aux->parameters(), torch::optim::AdamOptions(lr));
  }
  // The baselines' networks come last, so every other kind draws the same initial weights.
  if (g.has_imitation_policy()) {
    pi_imit = SeqNet(obs, action_in, pi_out, net);
    opt_imit = std::make_unique<torch::optim::Adam>(pi_imit->parameters(), torch::optim::AdamOptions(lr));
  }
  if (g.has_prior_critic()) {
    q_f = SeqNet(obs, action_in, 2 * head_width, net, critic_extra, critic_groups);
    q_f_tgt = SeqNet(obs, action_in, 2 * head_width, net, critic_extra, critic_groups);
    hard_update(*q_f_tgt, *q_f);
    opt_f = std::make_unique<torch::optim::Adam>(q_f->parameters(), torch::optim::AdamOptions(lr));
  }
  opt_pi = std::make_unique<torch::optim::Adam>(pi->parameters(), torch::optim::AdamOptions(lr));
  if (!q_params.empty()) opt_q = std::make_unique<torch::optim::Adam>(q_params, torch::optim::AdamOptions(lr));
}

void GuidedNetworks::soft_update_critics(double tau) {
  if (q_r) soft_update(*q_r_tgt, *q_r, tau);
  if (q_i) soft_update(*q_i_tgt, *q_i, tau);
}

ModuleList GuidedNetworks::modules() {
  return {{"pi", &pi},   {"pi_aux", &pi_aux},   {"q_r", &q_r}, {"q_r_tgt", &q_r_tgt},
          {"q_i", &q_i}, {"q_i_tgt", &q_i_tgt}, {"pi_imit", &pi_imit}, {"q_f", &q_f}, {"q_f_tgt", &q_f_tgt}};
}

OptimizerList GuidedNetworks::optimizers() {
  return {{"opt_pi", &opt_pi}, {"opt_aux", &opt_aux}, {"opt_q", &opt_q}, {"opt_imit", &opt_imit}, {"opt_f", &opt_f}};
}

PackedInput packed_input(const SequenceBatch& b, const ObsSpec& obs, torch::Tensor prev_action) {
  std::vector<int64_t> shape{b.num_positions()};
  for (auto s : obs.shape) shape.push_back(s);
  PackedInput in;
  in.obs = to_tensor(b.obs, shape);
  in.prev_action = std::move(prev_action);
  in.batch_sizes = torch::tensor(b.batch_sizes, torch::kLong);
  return in;
}

void write_string(torch::serialize::OutputArchive& ar, const std::string& key, const std::string& s) {
  ar.write(key, c10::IValue(s));
}

std::string read_string(torch::serialize::InputArchive& ar, const std::string& key) {
  c10::IValue v;
  ar.read(key, v);
  return v.toStringRef();
}

std::string save_guided_state(const ModuleList& modules, const OptimizerList& optimizers,
                              const GuidanceControl& control, int64_t updates, const std::string& name,
                              const TensorList& extra, const StringList& strings) {
  torch::serialize::OutputArchive ar;
  for (auto& [key, s] : strings) write_string(ar, key, s);
  for (auto& [key, t] : extra) ar.write(key, *t);
  for (auto& [key, m] : modules) {
    if (!*m) continue;
    torch::serialize::OutputArchive sub;
    (*m)->save(sub);
    ar.write(key, sub);
  }
  for (auto& [key, o] : optimizers) {
    if (!*o) continue;
    torch::serialize::OutputArchive sub;
    (*o)->save(sub);
    ar.write(key, sub);
  }
  std::ostringstream misc;
  misc.precision(17);
  misc << updates << ' ' << control.iter_diff_sum << ' ' << control.iter_spread_sum << ' ' << control.iter_count;
  write_string(ar, "lagrange", control.serialize_lagrange());
  write_string(ar, "misc", misc.str());
  write_string(ar, "name", name);
  std::ostringstream os;
  ar.save_to(os);
  return os.str();
}

void load_guided_state(const std::string& bytes, const ModuleList& modules, const OptimizerList& optimizers,
                       GuidanceControl& control, int64_t& updates, const std::string& name,
                       const TensorList& extra, StringList* strings) {
  torch::serialize::InputArchive ar;
  std::istringstream is(bytes);
  ar.load_from(is);
  if (read_string(ar, "name") != name)
    throw std::runtime_error("checkpoint holds algorithm '" + read_string(ar, "name") + "', config says '" + name + "'");
  for (auto& [key, t] : extra) ar.read(key, *t);
  if (strings)
    for (auto& [key, s] : *strings) s = read_string(ar, key);
  for (auto& [key, m] : modules) {
    if (!*m) continue;
    torch::serialize::InputArchive sub;
    ar.read(key, sub);
    (*m)->load(sub);
  }
  for (auto& [key, o] : optimizers) {
    if (!*o) continue;
    torch::serialize::InputArchive sub;
    ar.read(key, sub);
    (*o)->load(sub);
  }
  control.deserialize_lagrange(read_string(ar, "lagrange"));
  std::istringstream misc(read_string(ar, "misc"));
  misc >> updates >> control.iter_diff_sum >> control.iter_spread_sum >> control.iter_count;
}

void optimize(torch::optim::Adam& opt, const torch::Tensor& loss, const std::vector<torch::Tensor>& params,
              double grad_clip) {
  opt.zero_grad();
  loss.backward();
  if (grad_clip > 0) torch::nn::utils::clip_grad_norm_(params, grad_clip);
  opt.step();
}

}  // namespace tgrl
