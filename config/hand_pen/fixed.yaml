# Fixed coefficient on hand_pen (ablation): the touch-only student learns from reward plus c times
# the teacher's clipped cross-entropy, c frozen; no pi_R and no dual step. The same observation,
# teacher, networks and budget as config/hand_pen/tgrl.yaml. c = 0.3 is TGRL's starting value
# alpha / (1 + lambda_init); `algo.coef=3` is where hand TGRL with per-update dual steps ends
# (lambda 0, c = alpha).
seed: 0
threads: 1
env:
  name: hand_pen
  goal_max_angle: 1.0   # the same difficulty as the teacher (README: the difficulty knob)
teacher:
  name: policy
  path: config/hand_pen/teacher_policy_v4.pt   # v4 (README: "Teacher v4"); the tables before session 31 used v2, teacher_policy.pt
algo:
  name: fixed
  coef: 0.3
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
