// PBRS (Walsman et al. 2023, the off-policy version of the TGRL paper) on the guided discrete SAC,
// in two phases inside one learner (one run, one budget):
//  1. imitation (the first `imitation_steps` env steps): the imitation policy pi_f is trained by
//     cross-entropy to the teacher on the data it collects itself (TSL, supervised), and its task
//     critic Q_f (twin heads) on reward w.r.t. pi_f:
//       y_f = r + gamma (1 - d) sum_a' pi_f(a'|h') min Q_f^tgt(h',a');
//     pi_f acts and is what make_actor(Main) evaluates.
//  2. shaping (the rest): pi_f and Q_f are frozen; SAC (Q_R, pi) learns from scratch on
//       r' = r + k (gamma V_f(h') - V_f(h)),  V_f(h) = sum_a pi_f(a|h) min Q_f(h,a),  V_f(h') = 0 if terminal,
//     and pi acts. k is `potential_scale` (1: PBRS; 0: the same two phases with no shaping, the
//     ablation that separates the potential from the rest of the machinery). The phase changes at an iteration boundary: end_iteration counts the env steps
//     of the episodes collected, so the learner needs nothing from the trainer but those episodes.
#include <sstream>

#include "baseline_factories.hpp"
#include "guided_sac_discrete.hpp"
#include "tgrl_core/baselines.hpp"

namespace tgrl {

namespace {

/// Acts with pi_f while the learner imitates, with pi once it shapes; chosen at each episode's start.
class PhaseActor : public Actor {
 public:
  PhaseActor(std::unique_ptr<Actor> imitation, std::unique_ptr<Actor> main, const bool* shaping)
      : imit_(std::move(imitation)), main_(std::move(main)), shaping_(shaping) {
    pick();
  }
  void reset() override {
    pick();
    cur_->reset();
  }
  Vec act(const Vec& obs, bool deterministic, std::mt19937_64& rng) override {
    return cur_->act(obs, deterministic, rng);
  }
  Vec last_distribution() const override { return cur_->last_distribution(); }

 private:
  void pick() { cur_ = *shaping_ ? main_.get() : imit_.get(); }
  std::unique_ptr<Actor> imit_, main_;
  const bool* shaping_;
  Actor* cur_ = nullptr;
};

class PbrsDiscrete : public GuidedSacDiscrete {
 public:
  PbrsDiscrete(const AlgorithmContext& ctx, DiscreteSacConfig cfg, Guidance g, int64_t imitation_steps,
               double potential_scale)
      : GuidedSacDiscrete("pbrs", ctx, cfg, g), imitation_steps_(imitation_steps), scale_(potential_scale) {
    shaping_ = imitation_steps_ == 0;
  }
  std::unique_ptr<Actor> make_actor(PolicyId which) override {
    if (which != PolicyId::Main) return GuidedSacDiscrete::make_actor(which);  // refuses Aux
    return std::make_unique<PhaseActor>(seq_actor(nets_.pi_imit), seq_actor(nets_.pi), &shaping_);
  }
  /// The acting policy: pi_f while imitating, pi once shaping.
  void save_policy(const std::string& path) const override {
    torch::serialize::OutputArchive ar;
    (shaping_ ? nets_.pi : nets_.pi_imit)->save(ar);
    ar.save_to(path);
  }
  /// Into pi (pi_f has the same shape), and the main actor acts with pi from then on.
  void load_policy(const std::string& path) override {
    GuidedSacDiscrete::load_policy(path);
    shaping_ = true;
  }
  void end_iteration(const std::vector<const Episode*>& collected) override {
    for (const Episode* e : collected) steps_ += e->length();
    if (!shaping_ && steps_ >= imitation_steps_) shaping_ = true;
    GuidedSacDiscrete::end_iteration(collected);
  }

 protected:
  bool replace_update(const BatchView& v, Stats& st) override {
    if (shaping_) return false;
    const int64_t N = v.b.num_positions(), M = v.b.num_transitions();
    auto act = to_tensor(v.b.action, {M}).to(torch::kLong).unsqueeze(1);
    auto rew = to_tensor(v.b.reward, {M});
    auto logq = torch::log_softmax(nets_.pi_imit->forward(v.in), 1);
    torch::Tensor y;
    {
      torch::NoGradGuard ng;
      auto qn = logq.exp().index_select(0, v.nxt);
      auto qt = twin_min(nets_.q_f_tgt->forward(v.in).index_select(0, v.nxt), 0, K_);
      y = rew + (1.0 - v.done) * cfg_.gamma * (qn * qt).sum(1);
    }
    auto qc = nets_.q_f->forward(v.in).index_select(0, v.cur);
    auto loss_q = torch::mse_loss(qc.narrow(1, 0, K_).gather(1, act).squeeze(1), y) +
                  torch::mse_loss(qc.narrow(1, K_, K_).gather(1, act).squeeze(1), y);
    optimize(*nets_.opt_f, loss_q, nets_.q_f->parameters(), cfg_.grad_clip);
    auto t_prob = to_tensor(v.b.teacher, {N, K_}).index_select(0, v.cur);
    auto loss_pi = -(t_prob * logq.index_select(0, v.cur)).sum(1).mean();
    optimize(*nets_.opt_imit, loss_pi, nets_.pi_imit->parameters(), cfg_.grad_clip);
    soft_update(*nets_.q_f_tgt, *nets_.q_f, cfg_.tau);
    st.emplace_back("loss_q", loss_q.item<double>());
    st.emplace_back("loss_pi", loss_pi.item<double>());
    st.emplace_back("phase", 1.0);
    return true;
  }
  torch::Tensor task_reward(const BatchView& v, torch::Tensor reward) override {
    torch::NoGradGuard ng;
    auto pf = torch::softmax(nets_.pi_imit->forward(v.in), 1);
    auto value = (pf * twin_min(nets_.q_f->forward(v.in), 0, K_)).sum(1);  // V_f at every position
    auto shaped = pbrs_shaped_reward(reward, cfg_.gamma, value.index_select(0, v.nxt), value.index_select(0, v.cur),
                                     1.0 - v.done, scale_);
    auto f = shaped - reward;
    st_shaping_ = f.mean().item<double>();
    st_shaping_abs_ = f.abs().mean().item<double>();
    return shaped;
  }
  void after_actor(const BatchView& v, const torch::Tensor& p_c, Stats& st) override {
    st.emplace_back("phase", 2.0);
    st.emplace_back("shaping", st_shaping_);
    st.emplace_back("shaping_abs", st_shaping_abs_);
  }
  StringList extra_state() const override {
    return {{"pbrs", std::to_string(steps_) + " " + std::to_string(int(shaping_))}};
  }
  void restore_extra_state(const StringList& s) override {
    std::istringstream is(s.at(0).second);
    int sh = 0;
    if (!(is >> steps_ >> sh)) throw std::runtime_error("pbrs: corrupt state '" + s.at(0).second + "'");
    shaping_ = sh != 0;
  }

 private:
  int64_t imitation_steps_, steps_ = 0;
  double scale_;
  bool shaping_ = false;
  double st_shaping_ = 0, st_shaping_abs_ = 0;
};

}  // namespace

std::unique_ptr<Algorithm> make_pbrs(const AlgorithmContext& ctx, ConfigReader& r) {
  if (!ctx.action.discrete()) r.fail("name", "'pbrs' is implemented for discrete actions only");
  Guidance g;
  g.kind = Guidance::Kind::Pbrs;
  const int64_t steps = r.get_int("imitation_steps", 5000, 1, int64_t(1) << 40);
  const double scale = r.get_double("potential_scale", 1.0, 0.0, 10.0);
  return std::make_unique<PbrsDiscrete>(ctx, DiscreteSacConfig::from(r), g, steps, scale);
}

}  // namespace tgrl
