#include "guided_sac_continuous.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace tgrl {

namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // 0.5 log(2 pi)
constexpr char kActorFormat[] = "tgrl squashed-gaussian actor v1";

/// min of the twin heads 2k and 2k+1 of a [R, H] critic output -> [R]
torch::Tensor twin(const torch::Tensor& q, int64_t k) { return torch::min(q.select(1, 2 * k), q.select(1, 2 * k + 1)); }

/// log(1 - tanh(u)^2), stable for large |u|.
torch::Tensor log_one_minus_tanh2(const torch::Tensor& u) {
  return 2.0 * (std::log(2.0) - u - torch::softplus(-2.0 * u));
}

void check_finite(const Vec& v, const char* what) {
  for (float x : v)
    if (!std::isfinite(x)) throw InvalidInput(std::string(what) + " holds a non-finite value");
}
}  // namespace

ContinuousSacConfig::ContinuousSacConfig() {
  entropy = 0.01;
  epsilon = 0.0;
  soft_q = true;
  net.lstm = 128;
  net.obs_embed = 128;
  net.action_embed = 16;
  net.mlp = {512, 256, 128};
}

ContinuousSacConfig ContinuousSacConfig::from(ConfigReader& r) {
  ContinuousSacConfig c;
  c.read(r);
  c.log_std_min = r.get_double("log_std_min", c.log_std_min, -20.0, 10.0);
  c.log_std_max = r.get_double("log_std_max", c.log_std_max, -20.0, 10.0);
  if (!(c.log_std_min < c.log_std_max)) r.fail("log_std_max", "must exceed log_std_min");
  c.teacher_std_min = r.get_double("teacher_std_min", c.teacher_std_min, 1e-4, 100.0);
  c.ce_mean = r.get_enum("ce_reduce", "mean", {"mean", "sum"}) == "mean";
  c.estimator_samples = r.get_int("estimator_samples", c.estimator_samples, 1, 256);
  c.independent_twins = r.get_enum("critic_heads", "independent", {"independent", "shared"}) == "independent";
  c.init_policy = r.get_string("init_policy", "");
  c.init_policy_new_inputs = r.get_int("init_policy_new_inputs", 0, 0, int64_t{1} << 20);
  if (c.init_policy_new_inputs > 0 && c.init_policy.empty()) r.fail("init_policy_new_inputs", "needs init_policy");
  c.actor_warmup_updates = r.get_int("actor_warmup_updates", 0, 0, int64_t{1} << 40);
  return c;
}

ActionScale::ActionScale(const ActionSpec& a) : n(a.n) {
  if (a.discrete()) throw std::invalid_argument("needs a Box action space");
  if (a.n < 1 || static_cast<int64_t>(a.low.size()) != a.n || static_cast<int64_t>(a.high.size()) != a.n)
    throw std::invalid_argument("Box action space: low and high must hold n = " + std::to_string(a.n) + " bounds");
  for (int64_t i = 0; i < n; ++i) {
    if (!std::isfinite(a.low[i]) || !std::isfinite(a.high[i]) || !(a.low[i] < a.high[i]))
      throw std::invalid_argument("Box action space: bound " + std::to_string(i) + " is not finite with low < high");
    mid.push_back(0.5f * (a.low[i] + a.high[i]));
    half.push_back(0.5f * (a.high[i] - a.low[i]));
  }
  mid_t = to_tensor(mid, {1, n});
  half_t = to_tensor(half, {1, n});
}

// ------------------------------------------------------------------ actor
SquashedGaussianActor::SquashedGaussianActor(SeqNet net, int64_t obs_size, const ActionSpec& spec,
                                             double log_std_min, double log_std_max, double epsilon)
    : net_(std::move(net)), scale_(spec), obs_size_(obs_size), lo_(log_std_min), hi_(log_std_max), eps_(epsilon) {
  reset();
}

void SquashedGaussianActor::reset() {
  state_ = net_->initial_state();
  prev_ = torch::zeros({1, scale_.n});
}

Vec SquashedGaussianActor::act(const Vec& obs, bool deterministic, std::mt19937_64& rng) {
  if (static_cast<int64_t>(obs.size()) != obs_size_)
    throw InvalidInput("actor: observation of size " + std::to_string(obs.size()) + ", expected " +
                       std::to_string(obs_size_));
  check_finite(obs, "actor: observation");
  torch::NoGradGuard ng;
  const int64_t n = scale_.n;
  auto t = torch::from_blob(const_cast<float*>(obs.data()), {1, obs_size_}, torch::kFloat32);
  auto out = net_->step(t, prev_, state_).contiguous();
  const float* o = out.data_ptr<float>();
  Vec x(n);
  dist_.assign(2 * n, 0.f);
  const bool random = !deterministic && eps_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < eps_;
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unif(-1.0, 1.0);
  for (int64_t i = 0; i < n; ++i) {
    const double mu = o[i], sigma = std::exp(std::clamp<double>(o[n + i], lo_, hi_));
    const double tm = std::tanh(mu);
    dist_[i] = static_cast<float>(scale_.mid[i] + scale_.half[i] * tm);
    dist_[n + i] = static_cast<float>(scale_.half[i] * (1.0 - tm * tm) * sigma);
    x[i] = static_cast<float>(deterministic ? tm : random ? unif(rng) : std::tanh(mu + sigma * gauss(rng)));
  }
  prev_ = torch::from_blob(x.data(), {1, n}, torch::kFloat32).clone();
  Vec a(n);
  for (int64_t i = 0; i < n; ++i) {
    const float lo = scale_.mid[i] - scale_.half[i], hi = scale_.mid[i] + scale_.half[i];
    a[i] = std::clamp(scale_.mid[i] + scale_.half[i] * x[i], lo, hi);
  }
  return a;
}

// ------------------------------------------------------------------ actor files
void save_actor_file(const std::string& path, SeqNet& net, const ActorFile& m) {
  std::ostringstream meta;
  meta.precision(9);
  meta << "obs";
  for (auto s : m.obs.shape) meta << ' ' << s;
  meta << "\naction " << m.action.n << "\nlow";
  for (float x : m.action.low) meta << ' ' << x;
  meta << "\nhigh";
  for (float x : m.action.high) meta << ' ' << x;
  meta << "\nrecurrent " << m.net.recurrent << "\nlstm " << m.net.lstm << "\nobs_embed " << m.net.obs_embed
       << "\naction_embed " << m.net.action_embed << "\nmlp";
  for (auto h : m.net.mlp) meta << ' ' << h;
  meta << "\nlog_std " << m.log_std_min << ' ' << m.log_std_max << '\n';
  torch::serialize::OutputArchive ar, sub;
  net->save(sub);
  write_string(ar, "format", kActorFormat);
  write_string(ar, "meta", meta.str());
  ar.write("policy", sub);
  ar.save_to(path);
}

SeqNet load_actor_file(const std::string& path, ActorFile& m) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("policy file '" + path + "' does not exist");
  auto fail = [&](const std::string& what) { return std::runtime_error("policy file '" + path + "': " + what); };
  auto first_line = [](const char* w) {
    std::string s(w);
    return s.substr(0, s.find('\n'));
  };
  torch::serialize::InputArchive ar;
  std::string format, meta;
  try {
    ar.load_from(path);
    format = read_string(ar, "format");
    meta = read_string(ar, "meta");
  } catch (const std::exception& e) {
    throw fail("not a continuous actor saved by save_policy (" + first_line(e.what()) + ")");
  }
  if (format != kActorFormat) throw fail("unknown format '" + format + "'");
  std::istringstream is(meta);
  std::string line;
  m = ActorFile{};
  m.action.kind = ActionSpec::Kind::Box;
  int fields = 0;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "obs") {
      for (int64_t v; ls >> v;) m.obs.shape.push_back(v);
    } else if (key == "action") {
      ls >> m.action.n;
    } else if (key == "low") {
      for (float v; ls >> v;) m.action.low.push_back(v);
    } else if (key == "high") {
      for (float v; ls >> v;) m.action.high.push_back(v);
    } else if (key == "recurrent") {
      ls >> m.net.recurrent;
    } else if (key == "lstm") {
      ls >> m.net.lstm;
    } else if (key == "obs_embed") {
      ls >> m.net.obs_embed;
    } else if (key == "action_embed") {
      ls >> m.net.action_embed;
    } else if (key == "mlp") {
      m.net.mlp.clear();
      for (int64_t v; ls >> v;) m.net.mlp.push_back(v);
    } else if (key == "log_std") {
      ls >> m.log_std_min >> m.log_std_max;
    } else {
      throw fail("unknown metadata line '" + line + "'");
    }
    if (ls.fail() && !ls.eof()) throw fail("corrupt metadata line '" + line + "'");
    ++fields;
  }
  if (fields != 10 || m.obs.shape.empty() || m.action.n < 1) throw fail("incomplete metadata");
  try {
    SeqNet net(m.obs, m.action.n, 2 * m.action.n, m.net);
    torch::serialize::InputArchive sub;
    ar.read("policy", sub);
    net->load(sub);
    return net;
  } catch (const std::exception& e) {
    throw fail("weights do not match the stored network shape (" + first_line(e.what()) + ")");
  }
}

std::string actor_file_mismatch(const ActorFile& m, const ObsSpec& obs, const std::string& obs_name,
                                const ActionSpec& act) {
  if (m.obs.shape != obs.shape)
    return "saved for observations of shape " + m.obs.shape_string() + ", " + obs_name + " is " + obs.shape_string();
  if (m.action.n != act.n || m.action.low != act.low || m.action.high != act.high)
    return "saved for another action space (Box(" + std::to_string(m.action.n) + ") with other bounds than Box(" +
           std::to_string(act.n) + ")";
  return "";
}

// ------------------------------------------------------------------ learner
GuidedSacContinuous::GuidedSacContinuous(std::string name, const AlgorithmContext& ctx, ContinuousSacConfig cfg,
                                         Guidance g)
    : GuidedLearner(std::move(name), ctx, g), cfg_(cfg), scale_(ctx.action), n_(ctx.action.n),
      gen_(at::detail::createCPUGenerator(ctx.seed)) {
  torch::manual_seed(ctx.seed);
  nets_.build(ctx.obs, g_, cfg.net, cfg.lr, n_, 2 * n_, 1, n_, cfg.independent_twins ? 2 : 1);
  if (cfg.actor_warmup_updates > 0 && g_.kind == Guidance::Kind::TslSupervised)
    throw std::invalid_argument("actor_warmup_updates needs critics; supervised TSL has none");
  if (!cfg.init_policy.empty()) load_init_policy(resolve_data_path(cfg.init_policy));
}

void GuidedSacContinuous::load_init_policy(const std::string& path) {
  copy_actor_file(path, cfg_.init_policy_new_inputs, true);
}

void GuidedSacContinuous::load_policy(const std::string& path) { copy_actor_file(path, 0, false); }

void GuidedSacContinuous::copy_actor_file(const std::string& path, int64_t extra, bool into_aux) {
  auto fail = [&](const std::string& what) { return InitPolicyError("policy file '" + path + "': " + what); };
  ActorFile m;
  SeqNet src = [&] {
    try {
      return load_actor_file(path, m);
    } catch (const std::runtime_error& e) {
      throw InitPolicyError(e.what());
    }
  }();
  if (extra > 0) {
    if (ctx_.obs.is_image() || m.obs.is_image())
      throw fail("init_policy_new_inputs needs flat observations, not images");
    if (m.obs.size() + extra != ctx_.obs.size())
      throw fail("saved for " + std::to_string(m.obs.size()) + " observation values; this run has " +
                 std::to_string(ctx_.obs.size()) + ", not that plus init_policy_new_inputs = " + std::to_string(extra));
  }
  const ObsSpec& expected = extra > 0 ? m.obs : ctx_.obs;  // the action space is checked either way
  if (const std::string why = actor_file_mismatch(m, expected, "this run's observation", ctx_.action); !why.empty())
    throw fail(why);
  const NetConfig& a = m.net;
  const NetConfig& b = cfg_.net;
  if (a.recurrent != b.recurrent || a.obs_embed != b.obs_embed || a.action_embed != b.action_embed || a.mlp != b.mlp ||
      (a.recurrent && a.lstm != b.lstm))
    throw fail("its network (net: recurrent, lstm, obs_embed, action_embed, mlp) differs from this config's");
  if (m.log_std_min != cfg_.log_std_min || m.log_std_max != cfg_.log_std_max)
    throw fail("its log_std bounds differ from this config's log_std_min / log_std_max");
  // Same action and network config (and observation, or it plus `extra` inputs at the end).
  auto copy = [&](torch::nn::Module& dst) {
    try {
      if (extra > 0)
        widen_update(dst, *src);
      else
        hard_update(dst, *src);
    } catch (const std::invalid_argument& e) {
      throw fail(e.what());
    }
  };
  copy(*nets_.pi);
  if (into_aux && nets_.pi_aux) copy(*nets_.pi_aux);
}

std::unique_ptr<Actor> GuidedSacContinuous::make_actor(PolicyId which) {
  if (which == PolicyId::Aux && !g_.has_aux()) throw std::logic_error(name_ + " has no auxiliary policy");
  return std::make_unique<SquashedGaussianActor>(which == PolicyId::Aux ? nets_.pi_aux : nets_.pi, ctx_.obs.size(), ctx_.action,
                                                 cfg_.log_std_min, cfg_.log_std_max, cfg_.epsilon);
}

PackedInput GuidedSacContinuous::to_input(const SequenceBatch& b) const {
  const int64_t N = b.num_positions();
  auto prev = ((to_tensor(b.prev_action, {N, n_}) - scale_.mid_t) / scale_.half_t).clamp(-1.0, 1.0);
  return packed_input(b, ctx_.obs, prev * to_tensor(b.has_prev, {N, 1}));
}

GuidedSacContinuous::Sample GuidedSacContinuous::sample(SeqNet& net, const PackedInput& in) {
  Sample s;
  auto out = net->forward(in);
  s.mu = out.narrow(1, 0, n_);
  s.log_std = out.narrow(1, n_, n_).clamp(cfg_.log_std_min, cfg_.log_std_max);
  auto eps = torch::randn(s.mu.sizes(), gen_);
  auto u = s.mu + s.log_std.exp() * eps;
  s.x = torch::tanh(u);
  s.logp = (-0.5 * eps * eps - s.log_std - kHalfLog2Pi - log_one_minus_tanh2(u)).sum(1);
  return s;
}

Stats GuidedSacContinuous::update(const SequenceBatch& b) {
  const int64_t N = b.num_positions(), M = b.num_transitions();
  if (static_cast<int64_t>(b.obs.size()) != N * ctx_.obs.size() ||
      static_cast<int64_t>(b.prev_action.size()) != N * n_ ||
      static_cast<int64_t>(b.teacher.size()) != N * 2 * n_ || static_cast<int64_t>(b.action.size()) != M * n_)
    throw InvalidInput(name_ + ": batch sizes do not match the observation / Box(" + std::to_string(n_) + ") spec");
  const PackedInput in = to_input(b);
  auto cur = torch::tensor(b.cur, torch::kLong), nxt = torch::tensor(b.next, torch::kLong);
  auto act = ((to_tensor(b.action, {M, n_}) - scale_.mid_t) / scale_.half_t).clamp(-1.0, 1.0);
  auto rew = to_tensor(b.reward, {M}), done = to_tensor(b.done, {M});
  const double beta = cfg_.entropy, beta_q = cfg_.soft_q ? beta : 0.0, c = coef();
  const auto not_done = (1.0 - done) * cfg_.gamma;
  Stats st;

  // Teacher Gaussians in the normalized box.
  auto tl = to_tensor(b.teacher, {N, 2 * n_});
  auto t_mean = ((tl.narrow(1, 0, n_) - scale_.mid_t) / scale_.half_t).clamp(-1.0, 1.0);
  auto t_std = (tl.narrow(1, n_, n_) / scale_.half_t).clamp_min(cfg_.teacher_std_min);
  // Clipped log pi_bar(x | o^T) at the given rows.
  auto log_teacher = [&](const torch::Tensor& x, const torch::Tensor& rows) {
    auto m = t_mean.index_select(0, rows), s = t_std.index_select(0, rows);
    auto z = (x - m) / s;
    auto lp = -0.5 * z * z - s.log() - kHalfLog2Pi;
    return (cfg_.ce_mean ? lp.mean(1) : lp.sum(1)).clamp(-cfg_.ce_clip, cfg_.ce_clip);
  };

  if (g_.kind == Guidance::Kind::TslSupervised) {
    // Forward KL(teacher || pi) per dimension in pre-tanh coordinates.
    auto out = nets_.pi->forward(in).index_select(0, cur);
    auto mu = out.narrow(1, 0, n_), log_std = out.narrow(1, n_, n_).clamp(cfg_.log_std_min, cfg_.log_std_max);
    auto m = t_mean.index_select(0, cur).clamp(-0.999, 0.999);
    auto mt = torch::atanh(m);
    auto st_ = (t_std.index_select(0, cur) / (1.0 - m * m))
                   .clamp(std::exp(cfg_.log_std_min), std::exp(cfg_.log_std_max));
    auto var = (2.0 * log_std).exp();
    auto kl = log_std - st_.log() + (st_ * st_ + (mt - mu).pow(2)) / (2.0 * var) - 0.5;
    auto loss = kl.mean(1).mean();
    optimize(*nets_.opt_pi, loss, nets_.pi->parameters(), cfg_.grad_clip);
    ++updates_;
    st.emplace_back("loss_pi", loss.item<double>());
    st.emplace_back("policy_std", log_std.exp().mean().item<double>());
    return st;
  }

  Sample sp = sample(nets_.pi, in), sa;
  if (g_.has_aux()) sa = sample(nets_.pi_aux, in);
  const auto x_c = sp.x.index_select(0, cur), logp_c = sp.logp.index_select(0, cur);

  // ---- critic forward passes and targets (actions of pi at h', from this update's sample)
  torch::Tensor f_r, q_r_sa, f_i, q_i_sa, y_r, y_rm, y_ra, y_i;
  {
    torch::NoGradGuard ng;
    const auto xn = sp.x.index_select(0, nxt), logpn = sp.logp.index_select(0, nxt);
    if (g_.has_reward_critic()) {
      auto ft = nets_.q_r_tgt->trunk(in).index_select(0, nxt);
      auto qt = nets_.q_r_tgt->head_with(ft, xn);
      y_r = rew + not_done * (twin(qt, 0) - beta_q * logpn);
      if (g_.has_aux()) {
        // Task values without the entropy bonus, for the estimator (as the discrete learner).
        y_rm = rew + not_done * twin(qt, 1);
        y_ra = rew + not_done * twin(nets_.q_r_tgt->head_with(ft, sa.x.index_select(0, nxt)), 2);
      }
    }
    if (g_.has_imitation()) {
      auto qt = nets_.q_i_tgt->head_with(nets_.q_i_tgt->trunk(in).index_select(0, nxt), xn);
      const auto not_done_i = (1.0 - done) * cfg_.gamma_i();  // Q_I's own discount (imitation_gamma)
      y_i = not_done_i * (log_teacher(xn, nxt) + twin(qt, 0));
    }
  }
  if (g_.has_reward_critic()) f_r = nets_.q_r->trunk(in).index_select(0, cur);
  if (g_.has_imitation()) f_i = nets_.q_i->trunk(in).index_select(0, cur);

  // ---- actors, on the critics before their step (history features detached, heads frozen so
  // the actors' pass back-propagates to the actions only)
  for (auto* q : {&nets_.q_r, &nets_.q_i})
    if (*q) (*q)->set_head_requires_grad(false);
  torch::Tensor q_pi, q_aux, imit;
  torch::Tensor q_mix = torch::zeros({M});
  if (g_.has_reward_critic()) {
    q_pi = nets_.q_r->head_with(f_r.detach(), x_c);
    q_mix = q_mix + twin(q_pi, 0);
  }
  if (g_.has_imitation()) {
    imit = log_teacher(x_c, cur);
    q_mix = q_mix + c * (imit + twin(nets_.q_i->head_with(f_i.detach(), x_c), 0));
  }
  auto loss_pi = (beta * logp_c - q_mix).mean();
  torch::Tensor loss_aux, xa_c, logpa_c;
  auto actor_loss = loss_pi;
  if (g_.has_aux()) {
    xa_c = sa.x.index_select(0, cur);
    logpa_c = sa.logp.index_select(0, cur);
    q_aux = nets_.q_r->head_with(f_r.detach(), xa_c);
    loss_aux = (beta * logpa_c - twin(q_aux, 0)).mean();
    actor_loss = actor_loss + loss_aux;
    nets_.opt_aux->zero_grad();
  }
  for (auto* q : {&nets_.q_r, &nets_.q_i})
    if (*q) (*q)->set_head_requires_grad(true);

  // ---- critic losses at the stored actions
  torch::Tensor critic_loss = torch::zeros({});
  if (g_.has_reward_critic()) {
    q_r_sa = nets_.q_r->head_with(f_r, act);
    for (int64_t h = 0; h < q_r_sa.size(1); ++h)
      critic_loss = critic_loss + torch::mse_loss(q_r_sa.select(1, h), h < 2 ? y_r : (h < 4 ? y_rm : y_ra));
  }
  if (g_.has_imitation()) {
    q_i_sa = nets_.q_i->head_with(f_i, act);
    for (int64_t h = 0; h < 2; ++h) critic_loss = critic_loss + torch::mse_loss(q_i_sa.select(1, h), y_i);
  }
  if (updates_ >= cfg_.actor_warmup_updates) {  // during the warm-up only the critics learn
    nets_.opt_pi->zero_grad();
    actor_loss.backward();
    if (cfg_.grad_clip > 0) {
      torch::nn::utils::clip_grad_norm_(nets_.pi->parameters(), cfg_.grad_clip);
      if (g_.has_aux()) torch::nn::utils::clip_grad_norm_(nets_.pi_aux->parameters(), cfg_.grad_clip);
    }
    nets_.opt_pi->step();
    if (g_.has_aux()) nets_.opt_aux->step();
  }

  // ---- critics
  optimize(*nets_.opt_q, critic_loss, nets_.q_params, cfg_.grad_clip);

  // ---- Proposition 3 on this batch (task-only heads; V from sampled actions)
  double diff = 0, ndiff = 0, pd[4] = {0, 0, 0, 0};
  if (control_.wants_buffer_estimate()) {
    torch::NoGradGuard ng;
    auto v_m = twin(q_pi, 1), v_a = twin(q_aux, 2);
    if (cfg_.estimator_samples > 1) {
      auto fr = f_r.detach();
      auto mu_m = sp.mu.index_select(0, cur), sd_m = sp.log_std.index_select(0, cur).exp();
      auto mu_a = sa.mu.index_select(0, cur), sd_a = sa.log_std.index_select(0, cur).exp();
      for (int64_t k = 1; k < cfg_.estimator_samples; ++k) {
        auto xm = torch::tanh(mu_m + sd_m * torch::randn(mu_m.sizes(), gen_));
        auto xa = torch::tanh(mu_a + sd_a * torch::randn(mu_a.sizes(), gen_));
        v_m = v_m + twin(nets_.q_r->head_with(fr, xm), 1);
        v_a = v_a + twin(nets_.q_r->head_with(fr, xa), 2);
      }
      v_m = v_m / static_cast<double>(cfg_.estimator_samples);
      v_a = v_a / static_cast<double>(cfg_.estimator_samples);
    }
    auto q_sa = q_r_sa.detach();
    auto adv_m = (twin(q_sa, 1) - v_m).contiguous(), adv_a = (twin(q_sa, 2) - v_a).contiguous();
    diff = performance_difference(M, b.weight.data(), b.gamma_t.data(), adv_m.data_ptr<float>(),
                                  adv_a.data_ptr<float>());
    ndiff = control_.on_batch_estimate(diff, y_rm.std().item<double>());
    // Diagnostics: diff = (pd_aux_on_main + pd_aux_on_aux) - (pd_main_on_main + pd_main_on_aux),
    // the weighted sums of gamma^t A_p split by the policy that collected the step.
    auto wg = to_tensor(b.weight, {M}) * to_tensor(b.gamma_t, {M});
    auto by_aux = (torch::tensor(b.policy, torch::kLong) == static_cast<int64_t>(PolicyId::Aux)).to(torch::kFloat);
    pd[0] = (wg * adv_m * (1 - by_aux)).sum().item<double>();
    pd[1] = (wg * adv_m * by_aux).sum().item<double>();
    pd[2] = (wg * adv_a * (1 - by_aux)).sum().item<double>();
    pd[3] = (wg * adv_a * by_aux).sum().item<double>();
  }

  // ---- targets
  nets_.soft_update_critics(cfg_.tau);
  ++updates_;
  control_.on_update();

  st.emplace_back("loss_q", critic_loss.item<double>());
  st.emplace_back("loss_pi", loss_pi.item<double>());
  st.emplace_back("loss_aux", loss_aux.defined() ? loss_aux.item<double>() : 0.0);
  st.emplace_back("entropy", -logp_c.mean().item<double>());
  st.emplace_back("diff", diff);
  st.emplace_back("diff_norm", ndiff);
  if (control_.wants_buffer_estimate()) {
    st.emplace_back("pd_main_on_main", pd[0]);
    st.emplace_back("pd_main_on_aux", pd[1]);
    st.emplace_back("pd_aux_on_main", pd[2]);
    st.emplace_back("pd_aux_on_aux", pd[3]);
  }
  st.emplace_back("imitation", imit.defined() ? imit.mean().item<double>() : 0.0);
  st.emplace_back("policy_std", sp.log_std.exp().mean().item<double>());
  return st;
}

std::string GuidedSacContinuous::save_state() const {
  auto& nets = const_cast<GuidedNetworks&>(nets_);  // the lists hand out pointers; nothing is modified
  torch::Tensor gen_state = gen_.get_state();
  return save_guided_state(nets.modules(), nets.optimizers(), control_, updates_, name_,
                           {{"generator", &gen_state}});
}

void GuidedSacContinuous::load_state(const std::string& bytes) {
  torch::Tensor gen_state;
  load_guided_state(bytes, nets_.modules(), nets_.optimizers(), control_, updates_, name_, {{"generator", &gen_state}});
  gen_.set_state(gen_state);
}

void GuidedSacContinuous::save_policy(const std::string& path) const {
  ActorFile meta{ctx_.obs, ctx_.action, cfg_.net, cfg_.log_std_min, cfg_.log_std_max};
  save_actor_file(path, const_cast<SeqNet&>(nets_.pi), meta);
}

}  // namespace tgrl
