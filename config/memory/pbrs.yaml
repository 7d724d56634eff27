# PBRS (Walsman et al. 2023, off-policy) on Memory, same budget and machinery as tgrl.yaml.
seed: 0
threads: 1
env:
  name: memory
  obs: vector        # pixels: the paper's noisy 42x42x3 image of the 7x7 view (slower on CPU); vector: same content, 7x7x4 one-hot
  noise: 0.05
  max_steps: 121     # the paper's max episode length
teacher:
  name: oracle
  success_rate: 1.0  # < 1: with probability 1 - success_rate the teacher heads for the wrong cell
algo:
  name: pbrs
  imitation_steps: 5000  # phase 1: TSL policy pi_f and its value; then SAC on r + gamma V_f(h') - V_f(h)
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
  env_steps: 60000     # seed 0 at 60k: TGRL 0.71 (8,906 s here, 2-3 jobs sharing the 2 cores), TSL 0.54 (2,126 s); README
  episodes_per_iter: 5
  updates_per_iter: 200  # paper: 500 (CPU budget, as config/tiger_door)
  window: 25             # windows of <= 25 steps (zero initial state); 0: whole episodes
  window_sampling: episodes  # each episode equally likely, a window inside it
  batch: 32
  start_episodes: 5
  eval_every: 2
  eval_episodes: 20
  final_eval_episodes: 100
  checkpoint_every: 10
  stop_at_target: true   # end at the first 20-episode evaluation >= 95%, then the 100-episode final eval
