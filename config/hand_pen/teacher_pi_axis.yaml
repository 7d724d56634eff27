# The privileged teacher at the paper's goal range (goal_max_angle pi), from scratch, with
# env.axis_features: the pen's and the goal's world axes, their cross and dot products appended to
# the teacher observation (191 values instead of 181; README "Axis features"). Otherwise
# teacher.yaml at 500 updates per 10 episodes (the ratio that gave v2), with the buffer in the
# checkpoint so a kill resumes exactly:
#   tgrl_train --config config/hand_pen/teacher_pi_axis.yaml --out runs/hand_teacher_pi_axis --resume
# A teacher trained with it is loaded by a student config with env.axis_features: true (its
# observation size must match).
seed: 0
threads: 1
env:
  name: hand_pen
  observe: privileged
  goal_max_angle: 3.14159   # the paper's task ("xyz", any rotation)
  axis_features: true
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
  env_steps: 2000000
  episodes_per_iter: 10
  updates_per_iter: 500
  window: 1              # feed-forward: single transitions
  batch: 256
  start_episodes: 20
  eval_every: 5
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 25
  checkpoint_buffer: true
  keep_policies: true       # policies/policy_<env_steps>.pt at each checkpoint, for scripts/pick_policy
  buffer_steps: 1000000
  her_ratio: 0.0         # off: axis_features leaves no goal space to relabel
