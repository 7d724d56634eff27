# PBRS (Walsman et al. 2023, off-policy) on Lava Crossing, same budget and machinery as tgrl.yaml.
seed: 0
threads: 1
env:
  name: lava_crossing
  obs: vector        # pixels: the paper's noisy 30x30x3 image of the 5x5 view (slower on CPU); vector: same content, 5x5x4 one-hot
  noise: 0.05
  max_steps: 225     # the paper's max episode length
  rivers: 10
teacher:
  name: oracle
  success_rate: 1.0  # 0.8 / 0.4: the paper's sub-optimal teachers (Table 1); the committed teacher walks into the nearest lava
  # slip: 0.12 / mistakes: 0.04 (instead): the other two 40% constructions (README, "Sub-optimal teachers")
algo:
  name: pbrs
  imitation_steps: 40000  # phase 1: TSL policy pi_f and its value; then SAC on r + gamma V_f(h') - V_f(h).
                          # 40k, not Tiger Door's 5k: phase 1 should end with a converged imitation policy,
                          # and Lava TSL is at 0 at 5k, 0.95-1.00 from ~35k (README, "Lava baselines at HEAD")
  potential_scale: 1.0   # r + k (gamma V_f(h') - V_f(h)); 0: the same two phases without shaping (ablation)
  gamma: 0.9
  tau: 0.005
  lr: 3.0e-4
  entropy: 1.0       # fixed entropy weight (as config/tiger_door)
  epsilon: 0.1
  ce_clip: 18.0
  net:
    recurrent: true
    lstm: 128
    obs_embed: 16
    action_embed: 16
    mlp: [128, 128]
train:
  env_steps: 200000    # ~2 h here (shared 2-core box); TGRL seed 0: 0.97 at 200k (0 until ~31k, 1.00 on 20-episode evals from ~103k)
  episodes_per_iter: 5
  updates_per_iter: 200  # paper: 500 (CPU budget, as config/tiger_door)
  window: 15             # windows of <= 15 steps (zero initial state); 0: whole episodes
  window_sampling: episodes  # each episode equally likely, a window inside it
  batch: 32
  start_episodes: 5
  eval_every: 2
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 10
  stop_at_target: false  # full budget: Lava success climbs gradually; stopping at the first 20-episode eval >= 95% gave 0.82 where 200k gives 0.97 (README)
