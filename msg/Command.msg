# The action to take on the observation with `step_id`.
std_msgs/Header header
uint64 step_id
float32[] action  # discrete: one float holding the index; Box: one float per dimension
