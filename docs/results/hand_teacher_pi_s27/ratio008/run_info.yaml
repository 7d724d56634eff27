starts:
  - time: 2026-12-18T10:05:02Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/tgrl_train_s21 --config config/hand_pen/teacher_pi.yaml --out results/s24/hand_teacher_2rad --resume env.goal_max_angle=2.0
    from_env_step: 0
    environment: {}
    config:
      seed: 0
      threads: 1
      env:
        name: hand_pen
        observe: privileged
        goal_max_angle: 2.0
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
        actor_warmup_updates: 10000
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
        buffer_steps: 1000000
        her_ratio: 0.0
  - time: 2026-12-18T12:58:34Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/tgrl_train_s21 --config config/hand_pen/teacher_pi.yaml --out results/s24/hand_teacher_2rad --resume env.goal_max_angle=2.0
    from_env_step: 533594
    environment: {}
    config:
      seed: 0
      threads: 1
      env:
        name: hand_pen
        observe: privileged
        goal_max_angle: 2.0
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
        actor_warmup_updates: 10000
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
        buffer_steps: 1000000
        her_ratio: 0.0
  - time: 2026-12-18T15:54:54Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/tgrl_train_s21 --config config/hand_pen/teacher_pi.yaml --out results/s24/hand_teacher_2rad --resume env.goal_max_angle=2.0
    from_env_step: 1220536
    environment: {}
    config:
      seed: 0
      threads: 1
      env:
        name: hand_pen
        observe: privileged
        goal_max_angle: 2.0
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
        actor_warmup_updates: 10000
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
        buffer_steps: 1000000
        her_ratio: 0.0
  - time: 2026-12-18T19:45:16Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/tgrl_train_s21 --config config/hand_pen/teacher_pi.yaml --out results/s27/hand_teacher_pi_ratio008 --resume env.goal_max_angle=3.14159 train.env_steps=3700000 train.episodes_per_iter=120 train.updates_per_iter=1000 train.eval_every=1 train.checkpoint_every=2
    from_env_step: 1686510
    environment:
      {}
    config:
      seed: 0
      threads: 1
      env:
        name: hand_pen
        observe: privileged
        goal_max_angle: 3.14159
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
        actor_warmup_updates: 10000
        net:
          recurrent: false
          obs_embed: 128
          mlp: [256, 256]
      train:
        env_steps: 3700000
        episodes_per_iter: 120
        updates_per_iter: 1000
        window: 1
        batch: 256
        start_episodes: 20
        eval_every: 1
        eval_episodes: 20
        final_eval_episodes: 100
        checkpoint_every: 2
        checkpoint_buffer: true
        buffer_steps: 1000000
        her_ratio: 0.0
