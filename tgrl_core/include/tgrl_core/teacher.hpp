// The teacher interface: a black box on the privileged observation.
#pragma once
#include <cstdint>

#include "tgrl_core/types.hpp"

namespace tgrl {

class Teacher {
 public:
  virtual ~Teacher() = default;
  /// Called at the start of each episode (a sub-optimal teacher draws its per-episode choice here).
  virtual void reset(uint64_t seed) { (void)seed; }
  /// The action distribution for a privileged observation.
  virtual ActionDist act(const Vec& teacher_obs) = 0;
};

}  // namespace tgrl
