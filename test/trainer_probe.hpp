// Test helper shared by test_core and test_baselines: a fingerprint of a trainer's main policy.
#pragma once
#include <random>

#include "tgrl_core/trainer.hpp"

namespace tgrl {

/// Main-policy action distributions along a fixed sequence of six one-hot `dim`-float observations
/// (30: Tiger Door's vector size; 100: Lava Crossing's): equal vectors mean bitwise-equal policies
/// for the tests' purposes.
inline Vec probe(Trainer& t, int dim = 30) {
  auto actor = t.algorithm().make_actor(PolicyId::Main);
  std::mt19937_64 rng(0);
  Vec out;
  for (int i = 0; i < 6; ++i) {
    Vec obs(static_cast<size_t>(dim), 0.f);
    obs[i] = 1.f;
    actor->act(obs, true, rng);
    for (float x : actor->last_distribution()) out.push_back(x);
  }
  return out;
}

}  // namespace tgrl
