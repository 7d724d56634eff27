#include "tgrl_core/policy_teacher.hpp"

#include <algorithm>
#include <cmath>

#include "guided_sac_continuous.hpp"

namespace tgrl {

namespace {

class PolicyTeacher : public Teacher {
 public:
  PolicyTeacher(SeqNet net, const ActorFile& meta, const PolicyTeacherOptions& opt)
      : actor_(std::move(net), meta.obs.size(), meta.action, meta.log_std_min, meta.log_std_max, 0.0),
        n_(meta.action.n), opt_(opt) {}
  void reset(uint64_t) override { actor_.reset(); }
  ActionDist act(const Vec& teacher_obs) override {
    actor_.act(teacher_obs, true, rng_);  // deterministic: no randomness is drawn
    const Vec d = actor_.last_distribution();
    ActionDist out;
    out.mean.assign(d.begin(), d.begin() + n_);
    out.std.resize(n_);
    for (int64_t i = 0; i < n_; ++i)
      out.std[i] = static_cast<float>(opt_.deterministic ? opt_.std_floor : std::max<double>(opt_.std_floor, d[n_ + i]));
    return out;
  }

 private:
  SquashedGaussianActor actor_;
  int64_t n_;
  PolicyTeacherOptions opt_;
  std::mt19937_64 rng_{0};
};

}  // namespace

std::unique_ptr<Teacher> load_policy_teacher(const std::string& policy_path, const ObsSpec& obs,
                                             const ActionSpec& act, const PolicyTeacherOptions& opt) {
  auto fail = [&](const std::string& what) { return std::runtime_error("policy file '" + policy_path + "': " + what); };
  if (!(opt.std_floor > 0) || !std::isfinite(opt.std_floor)) throw fail("std_floor must be positive");
  if (act.discrete()) throw fail("a policy teacher needs a Box action space");
  ActorFile meta;
  SeqNet net = load_actor_file(policy_path, meta);
  if (const std::string why = actor_file_mismatch(meta, obs, "the teacher observation", act); !why.empty())
    throw fail(why);
  net->eval();
  return std::make_unique<PolicyTeacher>(std::move(net), meta, opt);
}

}  // namespace tgrl
