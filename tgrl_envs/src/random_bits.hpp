// Random numbers from raw generator bits rather than <random> distributions, whose algorithms
// differ between standard libraries: a seed then gives the same episode everywhere.
// (Private header of tgrl_envs.)
#pragma once
#include <random>

namespace tgrl::envs {

/// Uniform in [0, 1) from the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace tgrl::envs
