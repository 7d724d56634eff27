description: >
  Every method end to end on every gridworld at a tiny budget (a few updates per run): checks
  the whole pipeline (configs, training, checkpoints, final evaluation, tables, plots), not
  learning. Run by ctest (reproduce_ci), about 1-2 minutes on 2 cores.
seeds: [0]
envs: [tiger_door, lava_crossing, memory]
budget: {tiger_door: 300, lava_crossing: 500, memory: 300}
overrides: [train.updates_per_iter=2, train.batch=4, train.start_episodes=2, train.eval_every=1,
            train.eval_episodes=2, train.final_eval_episodes=3, train.checkpoint_every=1,
            train.stop_at_target=false]
methods:
  tgrl:
  tsl:
  rl:
  fixed:
  advisor:
  pbrs: {overrides: [algo.imitation_steps=150]}   # both phases inside the tiny budget
  cosil: {sweep: {key: algo.target_divergence, values: [0.3, 1.0]}}
# Sub-optimal teachers: teacher.success_rate (commit to failing at reset), and two other Lava
# constructions calibrated to the same rates with tgrl_teacher_eval (4000 episodes): per-step
# slips toward lava (sampled: 0.81 / 0.40) and fixed mistakes in hashed student views (argmax:
# 0.74 / 0.43; success moves in steps with `mistakes`, 0.008 gives 0.95).
table1:
  envs: [tiger_door, lava_crossing]
  teachers: [1.0, 0.8, 0.4]
  constructions:
    slip: {lava_crossing: {0.8: 0.04, 0.4: 0.12}}
    mistakes: {lava_crossing: {0.8: 0.009, 0.4: 0.04}}
lambda_init: {env: lava_crossing, values: [1, 9, 99]}
