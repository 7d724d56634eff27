starts:
  - time: 2026-12-25T15:19:57Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s56_bin/tgrl_train --config /work/main/config/memory/cosil.yaml --seed 2 --out /work/main/results/quick_s56/runs/memory/cosil_target_divergence3.0/s2 --resume train.env_steps=60000 algo.target_divergence=3.0
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 2
      threads: 1
      env:
        name: memory
        obs: vector
        noise: 0.05
        max_steps: 121
      teacher:
        name: oracle
        success_rate: 1.0
      algo:
        name: cosil
        target_divergence: 3.0
        coef_init: 0.01
        coef_lr: 3.0e-3
        gamma: 0.9
        tau: 0.005
        lr: 3.0e-4
        entropy: 1.0
        epsilon: 0.1
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 60000
        episodes_per_iter: 5
        updates_per_iter: 200
        window: 25
        window_sampling: episodes
        batch: 32
        start_episodes: 5
        eval_every: 2
        eval_episodes: 20
        final_eval_episodes: 100
        checkpoint_every: 10
        stop_at_target: true
