// The teacher interface: a black box on the privileged observation.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tgrl_core/types.hpp"

namespace tgrl {

class Teacher {
 public:
  virtual ~Teacher() = default;
  /// Called at the start of each episode (a sub-optimal teacher draws its per-episode choice here).
  virtual void reset(uint64_t seed) { (void)seed; }
  /// The action distribution for a privileged observation.
  virtual ActionDist act(const Vec& teacher_obs) = 0;

  /// True for a teacher whose labels arrive asynchronously (the ROS teacher node): the episode
  /// loop then never waits for a label between steps but calls episode_labels() once the episode
  /// is over, so the teacher's round trips overlap the episode instead of delaying every step.
  virtual bool deferred() const { return false; }
  /// A deferred teacher's labels for the `n` observations of the episode just run (reset
  /// observation first, the final one last). Throws EpisodeAborted when one cannot be had, so the
  /// episode is dropped, never trained on without its labels.
  virtual std::vector<ActionDist> episode_labels(size_t n) {
    (void)n;
    throw std::logic_error("episode_labels() on a teacher that is not deferred");
  }
};

}  // namespace tgrl
