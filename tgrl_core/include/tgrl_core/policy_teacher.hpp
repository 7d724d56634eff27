// A trained policy as a teacher: loads a squashed-Gaussian actor saved by save_policy() of a
// continuous learner (tgrl_train with algo rl/tgrl/... on an env whose student observation is the
// privileged one) and answers with its Gaussian on the privileged observation. Torch-free header.
#pragma once
#include <memory>
#include <string>

#include "tgrl_core/teacher.hpp"
#include "tgrl_core/types.hpp"

namespace tgrl {

struct PolicyTeacherOptions {
  /// Floor of the reported std (env action units); a trained actor's std can collapse.
  double std_floor = 0.05;
  /// true: report std = std_floor in every dimension (the teacher as its deterministic action).
  bool deterministic = false;
};

/// The file stores the network shape, observation shape and action bounds with the weights; they
/// must equal `obs` (the env's teacher observation) and `act` (its Box action space). The reported
/// distribution is the delta-method Gaussian of the squashed policy, in env units:
///   mean = mid + half tanh(mu) (the deterministic action), std = max(std_floor, half (1 - tanh(mu)^2) sigma).
/// A recurrent actor carries its LSTM state over an episode (reset() clears it); its previous-action
/// input is its own previous mean (a teacher does not see the action that was executed).
/// Throws std::runtime_error naming the file if it is missing, corrupt, not a continuous actor, or
/// saved for other observation / action spaces. act() throws InvalidInput on a wrong-sized or
/// non-finite observation.
std::unique_ptr<Teacher> load_policy_teacher(const std::string& policy_path, const ObsSpec& obs,
                                             const ActionSpec& act, const PolicyTeacherOptions& opt = {});

}  // namespace tgrl
