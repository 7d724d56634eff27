# The privileged teacher at the paper's goal range (goal_max_angle pi), continued from teacher v2
# (config/hand_pen/teacher_policy.pt: 63% at 1.0 rad, 17% sampled at pi). Only the actor is loaded
# (algo.init_policy); the critics, optimizers and buffer start fresh, and for actor_warmup_updates
# updates only the critics learn, so they fit the loaded policy before it follows their gradients.
# The rest is teacher.yaml at 500 updates per 10 episodes, the ratio that gave v2, with the buffer
# checkpointed so a kill resumes exactly:
#   tgrl_train --config config/hand_pen/teacher_pi.yaml --out runs/hand_teacher_pi [--resume]
seed: 0
threads: 1
env:
  name: hand_pen
  observe: privileged
  goal_max_angle: 3.14159   # the paper's task ("xyz", any rotation)
teacher:
  name: none
algo:
  name: rl
  gamma: 0.9
  tau: 0.005
  lr: 3.0e-4
  entropy: 0.01
  log_std_max: -1.0
  init_policy: config/hand_pen/teacher_policy.pt
  actor_warmup_updates: 10000   # 20 iterations (20k env steps) of critic-only updates
  net:
    recurrent: false
    obs_embed: 128
    mlp: [256, 256]
train:
  env_steps: 2000000
  episodes_per_iter: 10
  updates_per_iter: 500
  window: 1
  batch: 256
  start_episodes: 20
  eval_every: 5
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 25
  checkpoint_buffer: true
  keep_policies: true       # policies/policy_<env_steps>.pt at each checkpoint, for scripts/pick_policy
  buffer_steps: 1000000
  her_ratio: 0.0
