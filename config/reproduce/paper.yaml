description: >
  The paper's protocol (Appendix "Fair Hyperparameter Tuning"): 500 updates per 5 episodes, 5
  seeds, the 8-value COSIL D_bar sweep (COSIL_best / COSIL_avg), Table 1 and lambda_init on Lava
  Crossing. Budgets: Tiger Door 25k env steps as the paper plots it; Lava Crossing and Memory
  are our estimates (the paper gives no step counts for them). Weeks of CPU on 2 cores.
seeds: [0, 1, 2, 3, 4]
envs: [tiger_door, lava_crossing, memory]
budget: {tiger_door: 25000, lava_crossing: 500000, memory: 100000}
overrides: [train.updates_per_iter=500]
methods:
  tgrl:
  tsl:
  rl:
  fixed:
  advisor:
  pbrs:
  cosil: {sweep: {key: algo.target_divergence, values: [0.1, 0.3, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0]}}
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
