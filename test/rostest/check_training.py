#!/usr/bin/python3
"""rostest: a tiny lockstep training run through sim/teacher/learner, then policy_node deploys it."""
import json
import os
import shutil
import threading
import time
import unittest

import yaml

import rospy
import rostest
from tgrl.msg import Command, EnvStepResult, PolicySnapshot, TrainingStats


class Training(unittest.TestCase):
    def test_trains_publishes_stats_snapshot_and_deploys(self):
        rospy.init_node("check_training", anonymous=True)
        out = rospy.get_param("~out")
        lock = threading.Lock()
        stats, snaps, cmds, results, sim1 = [], [], [], [], []

        def keep(lst):
            def cb(m):
                with lock:
                    lst.append(m)
            return cb

        rospy.Subscriber("/policy_snapshot", PolicySnapshot, keep(snaps))
        rospy.Subscriber("/deploy/command", Command, keep(cmds))
        rospy.Subscriber("/deploy/step_result", EnvStepResult, keep(results))
        sim1_sub = rospy.Subscriber("/sim1/step_result", EnvStepResult, keep(sim1))
        # The learner waits for a training_stats subscriber (~wait_for_stats_subscribers) before it
        # trains, and training_stats is the last topic subscribed, once sim1's step_result is
        # connected: so no message of either is published before this node listens.
        final = os.path.join(out, "final_eval.json")
        deadline = time.time() + 100
        while sim1_sub.get_num_connections() == 0 and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        self.assertGreater(sim1_sub.get_num_connections(), 0, "/sim1/step_result has no publisher")
        rospy.Subscriber("/training_stats", TrainingStats, keep(stats))
        while time.time() < deadline and not rospy.is_shutdown():
            with lock:
                finished = os.path.exists(final) and snaps and snaps[-1].env_steps >= 300
                deployed = len(results) >= 5
            if finished and deployed:
                break
            time.sleep(0.2)
        with lock:
            self.assertTrue(stats, "no training_stats")
            self.assertGreaterEqual(stats[-1].env_steps, 300)
            self.assertTrue(any(s.evaluated for s in stats), "no evaluation reported")
            self.assertTrue(all(s.dropped_episodes == 0 for s in stats), "episodes were dropped")
            its = [s.iteration for s in stats]
            self.assertEqual(its, sorted(its))
            self.assertTrue(sim1, "the second sim namespace collected nothing")
            self.assertTrue(snaps, "no policy_snapshot")
            self.assertEqual(snaps[-1].algorithm, "tgrl")
            self.assertEqual(snaps[-1].env, "tiger_door")
            self.assertTrue(os.path.exists(snaps[-1].path), snaps[-1].path)
            self.assertTrue(cmds, "policy_node sent no command after loading the snapshot")
            self.assertGreaterEqual(len(results), 5, "the deployed policy did not drive the real-time sim")
        self.assertTrue(os.path.exists(final))
        with open(final) as f:
            js = json.load(f)
        self.assertEqual(js["env"], "tiger_door")
        self.assertGreaterEqual(js["env_steps"], 300)
        for name in ("metrics.csv", "policy.pt", "checkpoint.tgrl", "snapshot.tgrl", "run_info.yaml"):
            self.assertTrue(os.path.exists(os.path.join(out, name)), name)
        with open(os.path.join(out, "run_info.yaml")) as f:
            info = yaml.safe_load(f)
        self.assertEqual(len(info["starts"]), 1)
        start = info["starts"][0]
        self.assertIn("through the sim and teacher nodes", start["command"])
        self.assertEqual(start["from_env_step"], 0)
        self.assertEqual(start["config"]["env"]["name"], "tiger_door")
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("tgrl", "train_smoke", Training)
