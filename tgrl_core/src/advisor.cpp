// ADVISOR-off (Weihs et al. 2021; TGRL's version) on the guided discrete SAC. An auxiliary
// imitation policy pi_aux is trained by cross-entropy to the teacher only (on the same batches);
// per state, w = exp(-tau KL(pi_bar || pi_aux)) (clipped logs, see advisor_weight; no gradient
// through w, taken from pi_aux before its step) weighs the main actor's loss:
//   loss_pi = mean_h [ w CE(pi_bar, pi) + (1 - w) sum_a pi(a|h) (beta log pi(a|h) - Q_R(h,a)) ]
// Q_R is the task critic w.r.t. pi. pi_aux never acts.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "baseline_factories.hpp"
#include "guided_sac_discrete.hpp"
#include "tgrl_core/baselines.hpp"

namespace tgrl {

double advisor_weight(int64_t K, const float* teacher, const float* aux_logp, double tau, double ce_clip) {
  double kl = 0;
  for (int64_t k = 0; k < K; ++k) {
    if (!(teacher[k] > 0)) continue;  // 0 * (anything bounded) = 0
    const double lt = std::clamp(std::log(double(teacher[k])), -ce_clip, ce_clip);
    const double la = std::clamp(double(aux_logp[k]), -ce_clip, ce_clip);
    kl += teacher[k] * (lt - la);
  }
  return std::exp(-tau * std::max(0.0, kl));
}

namespace {

class AdvisorDiscrete : public GuidedSacDiscrete {
 public:
  AdvisorDiscrete(const AlgorithmContext& ctx, DiscreteSacConfig cfg, Guidance g, double tau)
      : GuidedSacDiscrete("advisor", ctx, cfg, g), tau_(tau) {}
  /// The mean imitation weight w of the last batch (the coefficient column of the logs).
  double coef() const override { return mean_w_; }

 protected:
  torch::Tensor actor_loss(const BatchView& v, const torch::Tensor& sac, const torch::Tensor& logp_c,
                           Stats& st) override {
    const int64_t N = v.b.num_positions();
    auto t_prob = to_tensor(v.b.teacher, {N, K_}).index_select(0, v.cur);
    auto logq = torch::log_softmax(nets_.pi_imit->forward(v.in), 1).index_select(0, v.cur);
    torch::Tensor w;
    {
      torch::NoGradGuard ng;
      // Same formula as advisor_weight: teacher-weighted clipped logs; pi_bar = 0 terms drop out.
      auto lq = logq.clamp(-cfg_.ce_clip, cfg_.ce_clip);
      auto lt = v.log_t.index_select(0, v.cur);
      auto kl = torch::where(t_prob > 0, t_prob * (lt - lq), torch::zeros_like(lq)).sum(1).clamp_min(0.0);
      w = torch::exp(-tau_ * kl);
    }
    auto loss_aux = -(t_prob * logq).sum(1).mean();
    optimize(*nets_.opt_imit, loss_aux, nets_.pi_imit->parameters(), cfg_.grad_clip);
    auto ce = -(t_prob * logp_c).sum(1);
    mean_w_ = w.mean().item<double>();
    st.emplace_back("advisor_w", mean_w_);
    st.emplace_back("loss_ce", ce.mean().item<double>());
    st.emplace_back("loss_rl", sac.mean().item<double>());
    st.emplace_back("loss_imit", loss_aux.item<double>());
    return (w * ce + (1.0 - w) * sac).mean();
  }
  StringList extra_state() const override {
    std::ostringstream os;
    os.precision(17);
    os << mean_w_;
    return {{"advisor_w", os.str()}};
  }
  void restore_extra_state(const StringList& s) override { mean_w_ = std::stod(s.at(0).second); }

 private:
  double tau_, mean_w_ = 0;
};

}  // namespace

std::unique_ptr<Algorithm> make_advisor(const AlgorithmContext& ctx, ConfigReader& r) {
  if (!ctx.action.discrete()) r.fail("name", "'advisor' is implemented for discrete actions only");
  Guidance g;
  g.kind = Guidance::Kind::Advisor;
  const double tau = r.get_double("kl_tau", 1.0, 0.0, 1e6);
  return std::make_unique<AdvisorDiscrete>(ctx, DiscreteSacConfig::from(r), g, tau);
}

}  // namespace tgrl
