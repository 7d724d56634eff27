# Progress of the learner, published after every training iteration.
std_msgs/Header header
uint64 env_steps
uint64 episodes
uint64 iteration
uint64 updates
uint64 dropped_episodes   # episodes abandoned (step / label timeout), never trained on
float64 wall_s
float64 env_steps_per_s   # training env steps per second of wall time, over the last iteration
float64 train_success     # pi's training episodes of the last iteration
float64 train_return
float64 aux_success       # pi_R's (TGRL), 0 otherwise
float64 aux_return
bool evaluated            # eval_* below are fresh (this iteration ran an evaluation)
float64 eval_success
float64 eval_return
float64 coef              # the balancing coefficient c
float64 lagrange_lambda   # the multiplier lambda ("lambda" is a Python keyword)
float64 loss_q
float64 loss_pi
float64 updates_per_s
