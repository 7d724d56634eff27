# A saved student policy, published by the learner after every save of policy.pt.
std_msgs/Header header
uint32 version     # 1, 2, ... per learner run
string path        # absolute path of the policy file (tgrl_core Algorithm::load_policy reads it)
string algorithm   # e.g. "tgrl"
string env         # e.g. "tiger_door"
uint64 env_steps   # training env steps when it was saved
