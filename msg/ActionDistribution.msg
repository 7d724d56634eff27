# A policy's or teacher's action distribution for the observation with `step_id`.
std_msgs/Header header
uint64 step_id
float32[] probs  # discrete actions: one probability per action (sums to 1); empty for Box
float32[] mean   # Box actions: per-dimension means; empty for discrete
float32[] std    # Box actions: per-dimension standard deviations (> 0)
