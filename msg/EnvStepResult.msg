# The outcome of executing the Command for `step_id` (the next observation has step_id + 1).
# (Named EnvStepResult, not StepResult: see EnvObservation.msg.)
std_msgs/Header header
uint64 step_id
uint32 episode      # the sim's episode counter (as in Observation)
uint32 step         # index in the episode of the observation acted on
float64 reward
bool terminated     # entered a terminal state (no bootstrapping)
bool truncated      # hit the time limit
bool success        # the task was solved (meaningful when the episode ends)
