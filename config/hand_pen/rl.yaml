# RL only (SAC with a fixed entropy coefficient, reward only) on the hand_pen touch student: the
# same observation, networks and budget as config/hand_pen/tgrl.yaml; no teacher.
seed: 0
threads: 1
env:
  name: hand_pen
  goal_max_angle: 1.0   # the same difficulty as the teacher (README: the difficulty knob)
teacher:
  name: none
algo:
  name: rl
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
