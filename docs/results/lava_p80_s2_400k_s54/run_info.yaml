starts:
  - time: 2026-12-25T06:44:37Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s49_final_bin/tgrl_train --config config/lava_crossing/tgrl.yaml --seed 2 --out results/diag_s53/lava_p80_s2_keep --resume train.env_steps=200000 teacher.success_rate=0.8 train.keep_policies=true
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 2
      threads: 1
      env:
        name: lava_crossing
        obs: vector
        noise: 0.05
        max_steps: 225
        rivers: 10
      teacher:
        name: oracle
        success_rate: 0.8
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
        epsilon: 0.1
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 200000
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
        stop_at_target: false
        keep_policies: true
  - time: 2026-12-25T07:54:25Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s49_final_bin/tgrl_train --config config/lava_crossing/tgrl.yaml --seed 2 --out results/diag_s53/lava_p80_s2_keep --resume train.env_steps=400000 teacher.success_rate=0.8 train.keep_policies=true
    from_env_step: 200004
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 2
      threads: 1
      env:
        name: lava_crossing
        obs: vector
        noise: 0.05
        max_steps: 225
        rivers: 10
      teacher:
        name: oracle
        success_rate: 0.8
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
        epsilon: 0.1
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 400000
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
        stop_at_target: false
        keep_policies: true
  - time: 2026-12-25T09:38:29Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/s49_final_bin/tgrl_train --config config/lava_crossing/tgrl.yaml --seed 2 --out results/diag_s53/lava_p80_s2_keep --resume train.env_steps=400000 teacher.success_rate=0.8 train.keep_policies=true
    from_env_step: 364646
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 2
      threads: 1
      env:
        name: lava_crossing
        obs: vector
        noise: 0.05
        max_steps: 225
        rivers: 10
      teacher:
        name: oracle
        success_rate: 0.8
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
        epsilon: 0.1
        ce_clip: 18.0
        net:
          recurrent: true
          lstm: 128
          obs_embed: 16
          action_embed: 16
          mlp: [128, 128]
      train:
        env_steps: 400000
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
        stop_at_target: false
        keep_policies: true
