#!/usr/bin/python3
"""rostest: rosbag record a scripted lockstep run (2 oracle episodes, 2 that bump into the wall
until the time limit) and compare eval_bag.py's report with what the driver observed."""
import json
import os
import signal
import subprocess
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from tgrl.msg import ActionDistribution, Command, EnvStepResult
from tgrl.srv import Reset

NS = "/sim0/"
TOPICS = [NS + t for t in ("observation", "step_result", "command", "teacher/action")]


class BagEval(unittest.TestCase):
    def test_record_and_evaluate(self):
        rospy.init_node("check_bag_eval", anonymous=True)
        bag = rospy.get_param("~bag")
        lock = threading.Lock()
        results, labels = {}, {}

        def put(d):
            def cb(m):
                with lock:
                    d[m.step_id] = m
            return cb

        rospy.Subscriber(NS + "step_result", EnvStepResult, put(results), tcp_nodelay=True)
        rospy.Subscriber(NS + "teacher/action", ActionDistribution, put(labels), tcp_nodelay=True)
        cmd = rospy.Publisher(NS + "command", Command, queue_size=10)
        rospy.wait_for_service(NS + "reset", timeout=30)
        reset = rospy.ServiceProxy(NS + "reset", Reset)
        # Its own process group: `rosbag record` is a wrapper around the recorder process, and
        # SIGINT must reach both (as Ctrl-C would) for the bag to be closed properly.
        rec = subprocess.Popen(["rosbag", "record", "-O", bag, "__name:=test_recorder"] + TOPICS,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        # Wait until the recorder subscribes to every topic (and we are connected to the sim).
        master = rosgraph.Master("/check_bag_eval")
        deadline = time.time() + 20
        while time.time() < deadline:
            subs = dict(master.getSystemState()[1])
            if all("/test_recorder" in subs.get(t, []) for t in TOPICS) and cmd.get_num_connections() > 0:
                break
            time.sleep(0.1)
        time.sleep(1.0)

        def wait(d, k):
            end = time.time() + 3
            while time.time() < end:
                with lock:
                    if k in d:
                        return d[k]
                time.sleep(0.005)
            self.fail("step id %d: nothing received" % k)

        returns, successes, agree = [], [], []
        for ep in range(4):
            sid = reset(seed=100 + ep).obs.step_id
            ret, done = 0.0, False
            while not done:
                lab = wait(labels, sid)
                best = max(range(4), key=lambda i: lab.probs[i])
                a = best if ep < 2 else 0  # episodes 2, 3: "up" into the wall until the time limit
                agree.append(1.0 if a == best else 0.0)
                m = Command()
                m.step_id, m.action = sid, [float(a)]
                cmd.publish(m)
                r = wait(results, sid)
                ret += r.reward
                done = r.terminated or r.truncated
                sid += 1
            returns.append(ret)
            successes.append(1.0 if r.success else 0.0)
        time.sleep(1.0)
        os.killpg(rec.pid, signal.SIGINT)
        rec.wait(timeout=20)
        end = time.time() + 20  # the recorder process closes the bag after the wrapper exits
        while time.time() < end and (not os.path.exists(bag) or os.path.exists(bag + ".active")):
            time.sleep(0.1)
        self.assertTrue(os.path.exists(bag), "rosbag record wrote no bag")
        out = subprocess.run([rospy.get_param("~eval_bag"), bag, "--json"], capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 0, out.stderr)
        js = json.loads(out.stdout)
        self.assertEqual(js["episodes"], 4)
        self.assertAlmostEqual(js["success_rate"], sum(successes) / 4)
        self.assertAlmostEqual(js["success_rate"], 0.5)
        self.assertAlmostEqual(js["mean_return"], sum(returns) / 4, places=4)
        self.assertAlmostEqual(js["agreement"], sum(agree) / len(agree), places=6)
        self.assertEqual(js["labelled_steps"], len(agree))
        self.assertEqual(list(js["namespaces"]), ["/sim0"])
        os.remove(bag)


if __name__ == "__main__":
    rostest.rosrun("tgrl", "bag_eval", BagEval)
