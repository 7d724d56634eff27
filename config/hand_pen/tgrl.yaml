# TGRL on hand_pen: the touch-only student (92 touch values, joint angles and velocities, previous
# action, goal) guided by the SAC teacher trained on the privileged observation
# (config/hand_pen/teacher_policy_v4.pt: teacher.yaml, then the 2.0 rad step of teacher_pi.yaml). The paper's alpha 3,
# lambda_init 9, mu 3e-3, entropy 0.01, LSTM 128, action embedding 16, windows of 30 steps; the
# networks and the budget are scaled to a 2-core CPU (a TGRL update at the paper's MLP and batch 128
# takes ~1 s here; with these settings ~0.14 s).
seed: 0
threads: 1
env:
  name: hand_pen
  goal_max_angle: 1.0   # the same difficulty as the teacher (README: the difficulty knob)
teacher:
  name: policy
  path: config/hand_pen/teacher_policy_v4.pt   # v4 (README: "Teacher v4"); the tables before session 31 used v2, teacher_policy.pt
algo:
  name: tgrl
  alpha: 3.0
  lambda_init: 9.0
  mu: 3.0e-3
  # Monte-Carlo (the authors' prototype's estimator): J_R(pi) - J_R(pi_R) from the returns of the
  # iteration's own pi and pi_R episodes. On the hand, Proposition 3 on replay batches
  # (`buffer`, the gridworlds' estimator) said pi_R was ahead at every evaluation row of every run
  # while the collected returns said pi was (README, Shadow Hand: "the estimator"), and lambda rose.
  estimator: monte_carlo
  # The iteration's D is stepped once per gradient update (50 here), the rate of the gridworld
  # runs. Measured (README, Shadow Hand, session 16): lambda reaches 0 (c = alpha = 3) by ~44k env
  # steps; 0.49 mean success over seeds 0-2 at 100k (teacher v2). `iteration` (one step per iteration, the
  # runs before session 16) moves lambda by ~0.4 in 100k env steps, c stays ~0.3: 0.20 (v2).
  lambda_step: update
  gamma: 0.9
  tau: 0.005
  lr: 3.0e-4
  entropy: 0.01
  net:
    recurrent: true
    lstm: 128
    obs_embed: 64        # paper: 128 (CPU budget; see README)
    action_embed: 16
    mlp: [256, 256]      # paper: [512, 256, 128]
train:
  env_steps: 50000
  episodes_per_iter: 10
  updates_per_iter: 150  # paper: 1000 per 120 episodes; 50 until session 38 (every hand student run before session 37 used 50: add train.updates_per_iter=50 to reproduce those); README, "Three times the updates"
  window: 30
  batch: 32
  start_episodes: 20
  eval_every: 5
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 10
  checkpoint_buffer: false
