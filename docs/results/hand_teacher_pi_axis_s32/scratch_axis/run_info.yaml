starts:
  - time: 2026-12-22T05:54:31Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/fc30/.ws/devel/lib/tgrl/tgrl_train --config config/hand_pen/teacher.yaml --seed 0 --out results/s32/teacher_pi_scratch/axis --resume train.env_steps=2000000 env.goal_max_angle=3.14159 train.updates_per_iter=500 train.checkpoint_buffer=true train.checkpoint_every=25 env.axis_features=true
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 0
      threads: 1
      env:
        name: hand_pen
        observe: privileged
        goal_max_angle: 3.14159
        axis_features: true
      teacher:
        name: none
      algo:
        name: rl
        gamma: 0.9
        tau: 0.005
        lr: 3.0e-4
        entropy: 0.01
        log_std_max: -1.0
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
