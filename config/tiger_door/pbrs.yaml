# PBRS (Walsman et al. 2023, off-policy) on Tiger Door, same budget and machinery as tgrl.yaml.
seed: 0
threads: 1
env:
  name: tiger_door
  obs: vector        # pixels: the paper's noisy 42x42x3 image (slower on CPU); vector: same content, 30 floats
  noise: 0.05
  max_steps: 100
teacher:
  name: oracle
  success_rate: 1.0  # 0.8 / 0.4: the paper's sub-optimal teachers (Table 1)
algo:
  name: pbrs
  imitation_steps: 5000  # phase 1: TSL policy pi_f and its value; then SAC on r + gamma V_f(h') - V_f(h)
  potential_scale: 1.0   # r + k (gamma V_f(h') - V_f(h)); 0: the same two phases without shaping (ablation)
  gamma: 0.9
  tau: 0.005
  lr: 3.0e-4
  entropy: 1.0       # fixed entropy weight; 0.1 lets the policy saturate on a wrong action before Q_I is fit
  epsilon: 0.3       # uniform-random actions while collecting (prototype 0.1; 0.1 left the 40%-teacher seed 2 at 0.53)
  ce_clip: 18.0
  net:
    recurrent: true
    lstm: 128
    obs_embed: 16
    action_embed: 16
    mlp: [128, 128]
train:
  env_steps: 20000      # the paper plots Tiger Door to 25k
  episodes_per_iter: 5
  updates_per_iter: 200  # paper: 500; 100 left seed 0 at imitation level (see README)
  window: 15             # windows of <= 15 steps (zero initial state); 0: whole episodes
  window_sampling: episodes  # each episode equally likely, a window inside it
  batch: 32
  start_episodes: 5
  eval_every: 2
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 10
  stop_at_target: true   # end at the first 20-episode evaluation >= 95%, then the 100-episode final eval
