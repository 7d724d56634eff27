# The privileged teacher for hand_pen: SAC (algo rl: reward only) on the privileged observation
# (touch + joints + goal + pen pose and velocity), feed-forward. Its policy.pt is shipped as
# config/hand_pen/teacher_policy.pt and loaded by the `policy` teacher (config/hand_pen/tgrl.yaml).
#   tgrl_train --config config/hand_pen/teacher.yaml --out runs/hand_teacher
seed: 0
threads: 1
env:
  name: hand_pen
  observe: privileged
  goal_max_angle: 1.0   # difficulty knob (rad); the paper's task is 3.14159 (see README)
teacher:
  name: none
algo:
  name: rl
  gamma: 0.9
  tau: 0.005
  lr: 3.0e-4
  entropy: 0.01          # fixed entropy coefficient (the paper's Hand setting)
  log_std_max: -1.0      # sigma <= 0.37 before tanh: full-range flailing drops the pen in ~20 steps
  net:
    recurrent: false
    obs_embed: 128
    mlp: [256, 256]
train:
  env_steps: 1000000    # the shipped weights (v2): 450k, then --resume to 1M, both with updates_per_iter=500 (see README)
  episodes_per_iter: 10
  updates_per_iter: 150
  window: 1              # feed-forward: single transitions
  batch: 256
  start_episodes: 20
  eval_every: 5
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 10
  checkpoint_buffer: false
  buffer_steps: 1000000
  her_ratio: 0.0         # hindsight relabelling (HER) off: 0.8 measured worse with this dense reward (README)
