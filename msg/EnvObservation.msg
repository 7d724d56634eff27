# One observation of an episode (the student's, on `observation`, or the teacher's privileged
# one, on `privileged/observation`), stamped with the sim's step id. (Named EnvObservation, not
# Observation: generated C++ types live in namespace tgrl, next to the core's tgrl::Observation.)
std_msgs/Header header
uint64 episode_seed  # the seed given to Env::reset for this episode (the teacher derives its own from it)
uint32 episode       # episode counter of this sim node (0 for its first episode)
uint32 step          # index of this observation within its episode (0 right after reset)
uint64 step_id       # unique per sim node, +1 per observation; a Command for this observation carries it
bool done            # the episode ended with this observation (no Command is expected for it)
float32[] data       # row-major values (CHW for images)
int64[] shape        # the ObsSpec shape, e.g. [30] or [3, 42, 42]
