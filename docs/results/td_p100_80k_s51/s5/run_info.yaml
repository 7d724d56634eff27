starts:
  - time: 2026-12-25T03:59:13Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s49_final_bin/tgrl_train --config config/tiger_door/tgrl.yaml --seed 5 --out results/diag_s51/td_p100_80k/s5 --resume train.env_steps=80000
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 5
      threads: 1
      env:
        name: tiger_door
        obs: vector
        noise: 0.05
        max_steps: 100
      teacher:
        name: oracle
        success_rate: 1.0
      algo:
        name: tgrl
        alpha: 3.0
        lambda_init: 9.0
        mu: 3.0e-3
        estimator: buffer
        lambda_step: update
        gamma: 0.9
        tau: 0.005
        lr: 3.0e-4
        entropy: 1.0
        epsilon: 0.3
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 80000
        episodes_per_iter: 5
        updates_per_iter: 200
        window: 15
        window_sampling: episodes
        batch: 32
        start_episodes: 5
        eval_every: 2
        eval_episodes: 20
        final_eval_episodes: 100
        checkpoint_every: 10
        stop_at_target: true
  - time: 2026-12-25T04:14:21Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s49_final_bin/tgrl_train --config config/tiger_door/tgrl.yaml --seed 5 --out results/diag_s51/td_p100_80k/s5 --resume train.env_steps=80000
    from_env_step: 13402
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 5
      threads: 1
      env:
        name: tiger_door
        obs: vector
        noise: 0.05
        max_steps: 100
      teacher:
        name: oracle
        success_rate: 1.0
      algo:
        name: tgrl
        alpha: 3.0
        lambda_init: 9.0
        mu: 3.0e-3
        estimator: buffer
        lambda_step: update
        gamma: 0.9
        tau: 0.005
        lr: 3.0e-4
        entropy: 1.0
        epsilon: 0.3
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 80000
        episodes_per_iter: 5
        updates_per_iter: 200
        window: 15
        window_sampling: episodes
        batch: 32
        start_episodes: 5
        eval_every: 2
        eval_episodes: 20
        final_eval_episodes: 100
        checkpoint_every: 10
        stop_at_target: true
