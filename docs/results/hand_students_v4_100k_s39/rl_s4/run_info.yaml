starts:
  - time: 2026-12-23T16:44:20Z
    host: vm
    cpu: AMD EPYC
    command: /tmp/fcf_b/.ws/devel/lib/tgrl/tgrl_train --config config/hand_pen/rl.yaml --seed 4 --out results/s39/hand_upi50/rl_s4 --resume train.env_steps=100000 train.updates_per_iter=50
    from_env_step: 0
    environment:
      OPENBLAS_CORETYPE: Haswell
    config:
      seed: 4
      threads: 1
      env:
        name: hand_pen
        goal_max_angle: 1.0
      teacher:
        name: none
      algo:
        name: rl
        gamma: 0.9
        tau: 0.005
        lr: 3.0e-4
        entropy: 0.01
        net:
          recurrent: true
          lstm: 128
          obs_embed: 64
          action_embed: 16
          mlp: [256, 256]
      train:
        env_steps: 100000
        episodes_per_iter: 10
        updates_per_iter: 50
        window: 30
        batch: 32
        start_episodes: 20
        eval_every: 5
        eval_episodes: 20
        final_eval_episodes: 100
        checkpoint_every: 10
        checkpoint_buffer: false
