starts:
  - time: 2026-12-21T23:35:26Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/bin30/tgrl_train --config config/hand_pen/teacher_pi.yaml --out results/s30/hand_teacher_2rad --resume env.goal_max_angle=2.0
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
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
  - time: 2026-12-22T08:30:01Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/bin32/tgrl_train --config config/hand_pen/teacher_pi.yaml --out results/s33/teacher_pi_from2rad --resume env.goal_max_angle=3.14159
    from_env_step: 950711
    environment:
      OPENBLAS_CORETYPE: Haswell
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
