#include "tgrl_core/lagrange.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tgrl {

double performance_difference(int64_t n, int64_t K, const float* weight, const float* gamma_t,
                              const int64_t* action, const float* q_main, const float* pi_main,
                              const float* q_aux, const float* pi_aux) {
  double d = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    const float* qm = q_main + i * K;
    const float* qa = q_aux + i * K;
    const float* pm = pi_main + i * K;
    const float* pa = pi_aux + i * K;
    double vm = 0, va = 0;
    for (int64_t k = 0; k < K; ++k) {
      vm += double(pm[k]) * qm[k];
      va += double(pa[k]) * qa[k];
    }
    const int64_t a = action[i];
    const double adv_main = qm[a] - vm, adv_aux = qa[a] - va;
    d += double(weight[i]) * gamma_t[i] * (adv_aux - adv_main);
  }
  return d;
}

double performance_difference(int64_t n, const float* weight, const float* gamma_t, const float* adv_main,
                              const float* adv_aux) {
  double d = 0.0;
  for (int64_t i = 0; i < n; ++i) d += double(weight[i]) * gamma_t[i] * (double(adv_aux[i]) - adv_main[i]);
  return d;
}

LagrangeMultiplier::LagrangeMultiplier(LagrangeConfig cfg) : cfg_(cfg), lambda_(cfg.lambda_init) {
  if (!(cfg.alpha > 0) || !(cfg.lambda_init >= 0) || !(cfg.mu >= 0) ||
      !(cfg.scale_decay >= 0 && cfg.scale_decay < 1))
    throw std::invalid_argument("LagrangeMultiplier: invalid configuration");
}

double LagrangeMultiplier::scale() const { return ema_weight_ > 0 ? ema_ / ema_weight_ : 0.0; }

double LagrangeMultiplier::step(double diff, double spread_sample) {
  if (!std::isfinite(diff) || !std::isfinite(spread_sample)) return 0.0;  // skip, never poison lambda
  ema_ = cfg_.scale_decay * ema_ + (1 - cfg_.scale_decay) * std::abs(spread_sample);
  ema_weight_ = cfg_.scale_decay * ema_weight_ + (1 - cfg_.scale_decay);
  const double s = scale();
  if (!(s > 0)) return 0.0;  // no spread yet (all values equal): nothing to compare
  const double nd = diff / s;
  if (!frozen_) lambda_ = std::max(0.0, lambda_ - cfg_.mu * nd);
  return nd;
}

std::string LagrangeMultiplier::serialize() const {
  std::ostringstream os;
  os.precision(17);
  os << lambda_ << ' ' << ema_ << ' ' << ema_weight_ << ' ' << frozen_;
  return os.str();
}

void LagrangeMultiplier::deserialize(const std::string& s) {
  std::istringstream is(s);
  if (!(is >> lambda_ >> ema_ >> ema_weight_ >> frozen_))
    throw std::runtime_error("LagrangeMultiplier: corrupt state '" + s + "'");
}

}  // namespace tgrl
