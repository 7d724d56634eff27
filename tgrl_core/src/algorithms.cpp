// The algorithm registry: the one list of learners. A new one is a file plus a line here.
#include <dlfcn.h>

#include "baseline_factories.hpp"
#include "guided_sac_continuous.hpp"
#include "guided_sac_discrete.hpp"
#include "tgrl_core/algorithm.hpp"

namespace tgrl {

namespace {

std::unique_ptr<Algorithm> make_guided(const std::string& name, const AlgorithmContext& ctx, ConfigReader& r,
                                       Guidance g) {
  if (ctx.action.discrete()) return std::make_unique<GuidedSacDiscrete>(name, ctx, DiscreteSacConfig::from(r), g);
  auto cfg = ContinuousSacConfig::from(r);  // Box actions: SAC with the Shadow Hand defaults
  try {
    return std::make_unique<GuidedSacContinuous>(name, ctx, cfg, g);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(r.where("name") + ": '" + name + "': " + e.what());
  } catch (const InitPolicyError& e) {
    throw ConfigError(r.where("init_policy") + ": " + e.what());
  }
}

std::unique_ptr<Algorithm> make_tgrl(const AlgorithmContext& ctx, ConfigReader& r) {
  Guidance g;
  g.kind = Guidance::Kind::Tgrl;
  g.lagrange.alpha = r.get_double("alpha", 3.0, 1e-9, 1e6);
  g.lagrange.lambda_init = r.get_double("lambda_init", 9.0, 0.0, 1e9);
  g.lagrange.mu = r.get_double("mu", 3e-3, 0.0, 1e6);
  g.lagrange.scale_decay = r.get_double("scale_decay", 0.99, 0.0, 0.999999);
  const std::string est = r.get_enum("estimator", "buffer", {"buffer", "monte_carlo", "greedy"});
  g.estimator = est == "buffer"        ? Guidance::Estimator::Buffer
                : est == "monte_carlo" ? Guidance::Estimator::MonteCarlo
                                       : Guidance::Estimator::Greedy;
  if (r.has("estimate_episodes") && est != "greedy")
    r.fail("estimate_episodes", "is read only with estimator: greedy (here '" + est + "')");
  g.estimate_episodes = r.get_int("estimate_episodes", g.estimate_episodes, 1, 100000);
  g.lambda_per_update = r.get_enum("lambda_step", "update", {"update", "iteration"}) == "update";
  return make_guided("tgrl", ctx, r, g);
}

std::unique_ptr<Algorithm> make_fixed(const AlgorithmContext& ctx, ConfigReader& r) {
  Guidance g;
  g.kind = Guidance::Kind::Fixed;
  g.fixed_coef = r.get_double("coef", 0.3, 0.0, 1e6);
  return make_guided("fixed", ctx, r, g);
}

std::unique_ptr<Algorithm> make_rl(const AlgorithmContext& ctx, ConfigReader& r) {
  Guidance g;
  g.kind = Guidance::Kind::RewardOnly;
  return make_guided("rl", ctx, r, g);
}

std::unique_ptr<Algorithm> make_tsl(const AlgorithmContext& ctx, ConfigReader& r) {
  Guidance g;
  g.kind = r.get_enum("loss", "rl", {"rl", "supervised"}) == "rl" ? Guidance::Kind::TslRl
                                                                   : Guidance::Kind::TslSupervised;
  return make_guided("tsl", ctx, r, g);
}

}  // namespace

const AlgorithmRegistry& algorithm_registry() {
  static const AlgorithmRegistry reg = [] {
    AlgorithmRegistry r("algorithm");
    r.add("tgrl", make_tgrl);     // Teacher Guided RL (Shenfeld et al. 2023)
    r.add("rl", make_rl);         // reward only (c = 0)
    r.add("tsl", make_tsl);       // teacher-student learning (imitation only)
    r.add("fixed", make_fixed);   // TGRL with a frozen coefficient (ablation)
    r.add("cosil", make_cosil);   // coefficient tuned to a target divergence (Nguyen et al. 2022)
    r.add("advisor", make_advisor);  // ADVISOR-off: imitation weighted by an auxiliary imitator (Weihs et al. 2021)
    r.add("pbrs", make_pbrs);     // imitation, its value, then SAC on shaped reward (Walsman et al. 2023)
    return r;
  }();
  return reg;
}

void Algorithm::load_policy(const std::string& path) {
  throw std::runtime_error(name() + " cannot load a saved policy ('" + path + "')");
}

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmContext& ctx, ConfigReader section) {
  const std::string name = section.get_string("name", "tgrl");
  if (!algorithm_registry().contains(name))
    section.fail("name", "unknown algorithm '" + name + "' (known: " + algorithm_registry().names_joined() + ")");
  auto algo = algorithm_registry().make(name, ctx, section);
  section.finish();
  return algo;
}

}  // namespace tgrl

namespace tgrl {
void set_compute_threads(int n) {
  // libtorch's OpenBLAS keeps its own pool whose idle threads spin in sched_yield; pin it too.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(n);
  torch::set_num_threads(n);
  static const bool interop_once = [] {  // may be set only once per process
    torch::set_num_interop_threads(1);
    return true;
  }();
  (void)interop_once;
}
}  // namespace tgrl
