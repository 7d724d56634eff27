// COSIL (Nguyen et al. 2022) on the guided discrete SAC: the actor maximizes Q_R + c (clipped
// log pi_bar + Q_I), as the fixed-coefficient learner, with c tuned after every actor step to hold
// the batch divergence H^X = mean_h E_{a~pi}[-clip(log pi_bar(a|o^T))] at the target D_bar.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "baseline_factories.hpp"
#include "guided_sac_discrete.hpp"
#include "tgrl_core/baselines.hpp"

namespace tgrl {

CosilCoefficient::CosilCoefficient(CosilConfig cfg) : cfg_(cfg) {
  if (!(cfg.coef_min > 0) || !(cfg.coef_max >= cfg.coef_min) || !(cfg.coef_init >= cfg.coef_min) ||
      !(cfg.coef_init <= cfg.coef_max) || !(cfg.lr >= 0) || !std::isfinite(cfg.target))
    throw std::invalid_argument("CosilCoefficient: invalid configuration");
  log_c_ = std::log(cfg.coef_init);
}

double CosilCoefficient::coef() const { return std::exp(log_c_); }

double CosilCoefficient::step(double hx) {
  if (!std::isfinite(hx)) return 0.0;
  // Adam (torch's defaults: betas 0.9 / 0.999, eps 1e-8, bias-corrected) on one scalar.
  constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  const double g = -coef() * (hx - cfg_.target);
  ++t_;
  m_ = b1 * m_ + (1 - b1) * g;
  v_ = b2 * v_ + (1 - b2) * g * g;
  const double bc1 = 1 - std::pow(b1, double(t_)), bc2 = 1 - std::pow(b2, double(t_));
  log_c_ -= cfg_.lr / bc1 * m_ / (std::sqrt(v_) / std::sqrt(bc2) + eps);
  log_c_ = std::clamp(log_c_, std::log(cfg_.coef_min), std::log(cfg_.coef_max));
  return g;
}

std::string CosilCoefficient::serialize() const {
  std::ostringstream os;
  os.precision(17);
  os << log_c_ << ' ' << m_ << ' ' << v_ << ' ' << t_;
  return os.str();
}

void CosilCoefficient::deserialize(const std::string& s) {
  std::istringstream is(s);
  if (!(is >> log_c_ >> m_ >> v_ >> t_)) throw std::runtime_error("CosilCoefficient: corrupt state '" + s + "'");
}

namespace {

class CosilDiscrete : public GuidedSacDiscrete {
 public:
  CosilDiscrete(const AlgorithmContext& ctx, DiscreteSacConfig cfg, Guidance g, CosilConfig cc)
      : GuidedSacDiscrete("cosil", ctx, cfg, g), coef_(cc) {}
  double coef() const override { return coef_.coef(); }

 protected:
  void after_actor(const BatchView& v, const torch::Tensor& p_c, Stats& st) override {
    const double hx = -(p_c * v.log_t.index_select(0, v.cur)).sum(1).mean().item<double>();
    coef_.step(hx);
    st.emplace_back("divergence", hx);
  }
  StringList extra_state() const override { return {{"cosil", coef_.serialize()}}; }
  void restore_extra_state(const StringList& s) override { coef_.deserialize(s.at(0).second); }

 private:
  CosilCoefficient coef_;
};

}  // namespace

std::unique_ptr<Algorithm> make_cosil(const AlgorithmContext& ctx, ConfigReader& r) {
  if (!ctx.action.discrete()) r.fail("name", "'cosil' is implemented for discrete actions only");
  Guidance g;
  g.kind = Guidance::Kind::Cosil;
  CosilConfig cc;
  cc.target = r.get_double("target_divergence", cc.target, 0.0, 1000.0);
  cc.coef_init = r.get_double("coef_init", cc.coef_init, cc.coef_min, cc.coef_max);
  cc.lr = r.get_double("coef_lr", cc.lr, 0.0, 1.0);
  auto cfg = DiscreteSacConfig::from(r);
  // H^X lies in [0, ce_clip]: a target above that can never be reached (c would only rise).
  if (cc.target > cfg.ce_clip)
    r.fail("target_divergence", "must not exceed ce_clip (" + std::to_string(cfg.ce_clip) +
                                    "): the clipped cross-entropy never gets larger");
  return std::make_unique<CosilDiscrete>(ctx, cfg, g, cc);
}

}  // namespace tgrl
