description: >
  Table 1 and the main figure at this project's CPU budget: the shipped configs (20k env steps on
  Tiger Door, 200k on Lava Crossing, 60k on Memory; 200 updates per 5 episodes), 3 seeds, a
  4-value COSIL D_bar sweep, lambda_init {1, 9, 99} on Lava Crossing. On the 2-core CI machine
  this is days of CPU (a Tiger Door run takes 2-16 min, a Lava Crossing run ~2 h at the full 200k budget); use
  --filter to run a part, and run it again to continue (finished runs are kept).
seeds: [0, 1, 2]
envs: [tiger_door, lava_crossing, memory]
budget: {tiger_door: 20000, lava_crossing: 200000, memory: 60000}
overrides: []
methods:
  tgrl:
  tsl:
  rl:
  fixed:
  advisor:
  pbrs:
  cosil: {sweep: {key: algo.target_divergence, values: [0.3, 1.0, 3.0, 10.0]}}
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
