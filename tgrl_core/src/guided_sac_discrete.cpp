#include "guided_sac_discrete.hpp"

#include <filesystem>
#include <sstream>

namespace tgrl {

DiscreteSacConfig DiscreteSacConfig::from(ConfigReader& r) {
  DiscreteSacConfig c;
  c.read(r);
  return c;
}

namespace {

class SeqActor : public Actor {
 public:
  SeqActor(SeqNet net, int64_t K, double epsilon) : net_(std::move(net)), K_(K), eps_(epsilon) { reset(); }
  void reset() override {
    state_ = net_->initial_state();
    prev_ = torch::zeros({1, K_});
  }
  Vec act(const Vec& obs, bool deterministic, std::mt19937_64& rng) override {
    torch::NoGradGuard ng;
    auto t = torch::from_blob(const_cast<float*>(obs.data()), {static_cast<int64_t>(obs.size())}, torch::kFloat32);
    auto logits = net_->step(t.unsqueeze(0), prev_, state_);
    auto p = torch::softmax(logits, 1).contiguous();
    const float* pp = p.data_ptr<float>();
    dist_.assign(pp, pp + K_);
    int64_t a = 0;
    if (deterministic) {
      a = argmax(dist_);
    } else if (std::uniform_real_distribution<double>(0, 1)(rng) < eps_) {
      a = std::uniform_int_distribution<int64_t>(0, K_ - 1)(rng);
    } else {
      a = std::discrete_distribution<int64_t>(dist_.begin(), dist_.end())(rng);
    }
    prev_ = torch::zeros({1, K_});
    prev_[0][a] = 1.0;
    return {static_cast<float>(a)};
  }
  Vec last_distribution() const override { return dist_; }

 private:
  SeqNet net_;
  int64_t K_;
  double eps_;
  std::tuple<torch::Tensor, torch::Tensor> state_;
  torch::Tensor prev_;
  Vec dist_;
};

}  // namespace

GuidedSacDiscrete::GuidedSacDiscrete(std::string name, const AlgorithmContext& ctx, DiscreteSacConfig cfg,
                                     Guidance g)
    : GuidedLearner(std::move(name), ctx, g), cfg_(cfg), K_(ctx.action.n) {
  if (!ctx.action.discrete()) throw std::invalid_argument(name_ + ": needs a discrete action space");
  torch::manual_seed(ctx.seed);
  nets_.build(ctx.obs, g_, cfg.net, cfg.lr, K_, K_, K_, 0);
}

std::unique_ptr<Actor> GuidedSacDiscrete::seq_actor(SeqNet net) const {
  return std::make_unique<SeqActor>(std::move(net), K_, cfg_.epsilon);
}

std::unique_ptr<Actor> GuidedSacDiscrete::make_actor(PolicyId which) {
  if (which == PolicyId::Aux) {
    if (!g_.has_aux()) throw std::logic_error(name_ + " has no auxiliary policy");
    return seq_actor(nets_.pi_aux);
  }
  return seq_actor(nets_.pi);
}

PackedInput GuidedSacDiscrete::to_input(const SequenceBatch& b) const {
  const int64_t N = b.num_positions();
  auto prev = to_tensor(b.prev_action, {N}).to(torch::kLong);
  return packed_input(b, ctx_.obs, torch::one_hot(prev, K_).to(torch::kFloat32) * to_tensor(b.has_prev, {N, 1}));
}

Stats GuidedSacDiscrete::update(const SequenceBatch& b) {
  using K = Guidance::Kind;
  const int64_t N = b.num_positions(), M = b.num_transitions();
  const PackedInput in = to_input(b);
  auto cur = torch::tensor(b.cur, torch::kLong), nxt = torch::tensor(b.next, torch::kLong);
  auto act = to_tensor(b.action, {M}).to(torch::kLong).unsqueeze(1);
  auto rew = to_tensor(b.reward, {M}), done = to_tensor(b.done, {M});
  const double beta = cfg_.entropy, gamma = cfg_.gamma;
  const double beta_q = cfg_.soft_q ? beta : 0.0;  // entropy bonus inside the critic's values
  const double c = coef();
  Stats st;

  // Teacher log-probabilities, clipped (the paper's bounded cross-entropy).
  auto log_t = torch::log(to_tensor(b.teacher, {N, K_}).clamp_min(1e-30)).clamp(-cfg_.ce_clip, cfg_.ce_clip);
  const BatchView view{b, in, cur, nxt, done, log_t};
  if (replace_update(view, st)) {
    ++updates_;
    return st;
  }
  rew = task_reward(view, rew);

  auto logits = nets_.pi->forward(in);
  auto logp = torch::log_softmax(logits, 1);
  auto p = logp.exp();

  if (g_.kind == K::TslSupervised) {  // cross-entropy to the teacher on student-collected data
    auto t_prob = to_tensor(b.teacher, {N, K_});
    auto loss = -(t_prob * logp).sum(1).index_select(0, cur).mean();
    nets_.opt_pi->zero_grad();
    loss.backward();
    nets_.opt_pi->step();
    ++updates_;
    st.emplace_back("loss_pi", loss.item<double>());
    return st;
  }

  torch::Tensor logp_a, p_a;
  if (g_.has_aux()) {
    logp_a = torch::log_softmax(nets_.pi_aux->forward(in), 1);
    p_a = logp_a.exp();
  }

  // ---- critics
  torch::Tensor q_r, q_i, y_r, y_rm;
  torch::Tensor critic_loss = torch::zeros({});
  {
    torch::Tensor pn, logpn;
    {
      torch::NoGradGuard ng;
      pn = p.index_select(0, nxt);
      logpn = logp.index_select(0, nxt);
    }
    const auto not_done = (1.0 - done) * gamma;
    if (g_.has_reward_critic()) {
      q_r = nets_.q_r->forward(in);
      torch::Tensor y_ra;
      {
        torch::NoGradGuard ng;
        auto qt = nets_.q_r_tgt->forward(in).index_select(0, nxt);
        y_r = rew + not_done * (pn * (twin_min(qt, 0, K_) - beta_q * logpn)).sum(1);
        if (g_.has_aux()) {
          // Task values without the entropy bonus: the estimator compares J_R, and a soft value
          // would credit the more random policy with its entropy.
          auto pan = p_a.index_select(0, nxt);
          y_rm = rew + not_done * (pn * twin_min(qt, 2, K_)).sum(1);
          y_ra = rew + not_done * (pan * twin_min(qt, 4, K_)).sum(1);
        }
      }
      auto qc = q_r.index_select(0, cur);
      for (int64_t h = 0; h < (g_.has_aux() ? 6 : 2); ++h) {
        auto qh = qc.narrow(1, h * K_, K_).gather(1, act).squeeze(1);
        critic_loss = critic_loss + torch::mse_loss(qh, h < 2 ? y_r : (h < 4 ? y_rm : y_ra));
      }
    }
    if (g_.has_imitation()) {
      q_i = nets_.q_i->forward(in);
      torch::Tensor y_i;
      {
        torch::NoGradGuard ng;
        auto qt = nets_.q_i_tgt->forward(in).index_select(0, nxt);
        const auto not_done_i = (1.0 - done) * cfg_.gamma_i();  // Q_I's own discount (imitation_gamma)
        y_i = not_done_i * (pn * (log_t.index_select(0, nxt) + twin_min(qt, 0, K_))).sum(1);
      }
      auto qc = q_i.index_select(0, cur);
      for (int64_t h = 0; h < 2; ++h)
        critic_loss = critic_loss + torch::mse_loss(qc.narrow(1, h * K_, K_).gather(1, act).squeeze(1), y_i);
    }
    nets_.opt_q->zero_grad();
    critic_loss.backward();
    if (cfg_.grad_clip > 0) {
      if (g_.has_reward_critic()) torch::nn::utils::clip_grad_norm_(nets_.q_r->parameters(), cfg_.grad_clip);
      if (g_.has_imitation()) torch::nn::utils::clip_grad_norm_(nets_.q_i->parameters(), cfg_.grad_clip);
    }
    nets_.opt_q->step();
  }

  // ---- actors (critic values from this update's forward pass, detached)
  auto p_c = p.index_select(0, cur), logp_c = logp.index_select(0, cur);
  torch::Tensor q_mix = torch::zeros({M, K_});
  torch::Tensor qr_main;
  if (g_.has_reward_critic()) {
    qr_main = twin_min(q_r.detach().index_select(0, cur), 0, K_);
    q_mix = q_mix + qr_main;
  }
  if (g_.has_imitation()) {
    auto qi = twin_min(q_i.detach().index_select(0, cur), 0, K_);
    q_mix = q_mix + c * (log_t.index_select(0, cur) + qi);
    st.emplace_back("q_i", (p_c.detach() * qi).sum(1).mean().item<double>());  // E_pi[Q_I]: the future cross-entropy
  }
  auto loss_pi = actor_loss(view, (p_c * (beta * logp_c - q_mix)).sum(1), logp_c, st);
  nets_.opt_pi->zero_grad();
  loss_pi.backward();
  if (cfg_.grad_clip > 0) torch::nn::utils::clip_grad_norm_(nets_.pi->parameters(), cfg_.grad_clip);
  nets_.opt_pi->step();
  after_actor(view, p_c.detach(), st);

  double loss_aux = 0, diff = 0, ndiff = 0;
  if (g_.has_aux()) {
    auto pa_c = p_a.index_select(0, cur), logpa_c = logp_a.index_select(0, cur);
    auto l = (pa_c * (beta * logpa_c - qr_main)).sum(1).mean();
    nets_.opt_aux->zero_grad();
    l.backward();
    if (cfg_.grad_clip > 0) torch::nn::utils::clip_grad_norm_(nets_.pi_aux->parameters(), cfg_.grad_clip);
    nets_.opt_aux->step();
    loss_aux = l.item<double>();

    if (control_.wants_buffer_estimate()) {
      // Proposition 3 on this batch, on the task-only heads of pi and pi_R.
      auto qcur = q_r.detach().index_select(0, cur);
      auto qm = twin_min(qcur, 2, K_).contiguous(), qa = twin_min(qcur, 4, K_).contiguous();
      auto pm = p_c.detach().contiguous(), pa = pa_c.detach().contiguous();
      auto a64 = act.squeeze(1).contiguous();
      diff = performance_difference(M, K_, b.weight.data(), b.gamma_t.data(), a64.data_ptr<int64_t>(),
                                    qm.data_ptr<float>(), pm.data_ptr<float>(), qa.data_ptr<float>(),
                                    pa.data_ptr<float>());
      ndiff = control_.on_batch_estimate(diff, y_rm.std().item<double>());
    }
  }

  // ---- targets
  nets_.soft_update_critics(cfg_.tau);
  ++updates_;
  control_.on_update();

  st.emplace_back("loss_q", critic_loss.item<double>());
  st.emplace_back("loss_pi", loss_pi.item<double>());
  st.emplace_back("loss_aux", loss_aux);
  st.emplace_back("entropy", -(p_c * logp_c).sum(1).mean().item<double>());
  st.emplace_back("diff", diff);
  st.emplace_back("diff_norm", ndiff);
  if (g_.has_reward_critic() && K_ >= 2) {  // the margin the greedy policy reads: best minus second-best Q_R
    auto top = std::get<0>(qr_main.topk(2, 1));
    st.emplace_back("q_gap", (top.select(1, 0) - top.select(1, 1)).mean().item<double>());
  }
  return st;
}

std::string GuidedSacDiscrete::save_state() const {
  auto& nets = const_cast<GuidedNetworks&>(nets_);  // the lists hand out pointers; nothing is modified
  return save_guided_state(nets.modules(), nets.optimizers(), control_, updates_, name_, {}, extra_state());
}

void GuidedSacDiscrete::load_state(const std::string& bytes) {
  StringList extra = extra_state();  // the keys to read back
  load_guided_state(bytes, nets_.modules(), nets_.optimizers(), control_, updates_, name_, {}, &extra);
  restore_extra_state(extra);
}

void GuidedSacDiscrete::save_policy(const std::string& path) const {
  torch::serialize::OutputArchive ar;
  nets_.pi->save(ar);
  ar.save_to(path);
}

void GuidedSacDiscrete::load_policy(const std::string& path) {
  auto fail = [&](const std::string& what) { return std::runtime_error("policy file '" + path + "': " + what); };
  if (!std::filesystem::is_regular_file(path)) throw fail("does not exist");
  // Read into a scratch network of this policy's shape, so a file for another network is refused
  // with the policy untouched (torch's load replaces tensors without comparing their shapes).
  SeqNet loaded(ctx_.obs, K_, K_, cfg_.net);
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    loaded->load(ar);
  } catch (const std::exception& e) {
    const std::string w = e.what();
    throw fail("not a discrete policy saved by save_policy (" + w.substr(0, w.find('\n')) + ")");
  }
  const auto src = loaded->named_parameters();
  auto dst = nets_.pi->named_parameters();
  if (src.size() != dst.size()) throw fail("made for another network (net: recurrent, lstm, embeddings, mlp)");
  for (const auto& item : dst) {
    const torch::Tensor* t = src.find(item.key());
    if (!t || t->sizes() != item.value().sizes())
      throw fail("made for another network or observation: parameter '" + item.key() + "' differs");
  }
  hard_update(*nets_.pi, *loaded);
}

}  // namespace tgrl
