#!/usr/bin/python3
"""rostest: sim_node / teacher_node topic contract on Tiger Door (vector obs, 4 actions)."""
import copy
import math
import os
import signal
import threading
import time
import unittest
import xmlrpc.client

import rospy
import rostest
from tgrl.msg import ActionDistribution, Command, EnvObservation, EnvStepResult, EnvTransition
from tgrl.srv import Reset

NS = "/sim0/"


def node_pid(name):
    """The pid of a running node, from the master and the node's own XML-RPC API."""
    code, msg, uri = rospy.get_master().lookupNode(name)
    if code != 1:
        raise RuntimeError("lookupNode(%s): %s" % (name, msg))
    code, msg, pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
    if code != 1:
        raise RuntimeError("getPid(%s): %s" % (name, msg))
    return pid


class Stream:
    def __init__(self):
        self.lock = threading.Lock()
        self.obs, self.priv, self.results, self.labels, self.transitions = {}, {}, {}, {}, {}
        rospy.Subscriber(NS + "observation", EnvObservation, self.put(self.obs), tcp_nodelay=True)
        rospy.Subscriber(NS + "privileged/observation", EnvObservation, self.put(self.priv), tcp_nodelay=True)
        rospy.Subscriber(NS + "step_result", EnvStepResult, self.put(self.results), tcp_nodelay=True)
        rospy.Subscriber(NS + "teacher/action", ActionDistribution, self.put(self.labels), tcp_nodelay=True)
        rospy.Subscriber(NS + "transition", EnvTransition, self.put_transition, tcp_nodelay=True)
        self.cmd = rospy.Publisher(NS + "command", Command, queue_size=10)
        rospy.wait_for_service(NS + "reset", timeout=30)
        self.reset_srv = rospy.ServiceProxy(NS + "reset", Reset)
        deadline = time.time() + 20
        while self.cmd.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)  # let the subscribers connect

    def put(self, d):
        def cb(m):
            with self.lock:
                d[m.step_id] = m
        return cb

    def put_transition(self, m):
        with self.lock:
            self.transitions[m.result.step_id] = m

    def wait(self, d, step_id, timeout=3.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if step_id in d:
                    return d[step_id]
            time.sleep(0.005)
        return None

    def send(self, step_id, action):
        m = Command()
        m.header.stamp = rospy.Time.now()
        m.step_id = step_id
        m.action = action
        self.cmd.publish(m)


class Contract(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_contract", anonymous=True)
        cls.s = Stream()

    def test_reset_observation_and_label(self):
        r = self.s.reset_srv(seed=7)
        self.assertTrue(r.ok, r.message)
        self.assertEqual(list(r.obs.shape), [30])
        self.assertEqual(len(r.obs.data), 30)
        self.assertEqual(r.obs.step, 0)
        self.assertEqual(r.obs.episode_seed, 7)
        self.assertFalse(r.obs.done)
        o = self.s.wait(self.s.obs, r.obs.step_id)
        self.assertIsNotNone(o, "reset observation not published")
        self.assertEqual(list(o.data), list(r.obs.data))
        p = self.s.wait(self.s.priv, r.obs.step_id)
        self.assertIsNotNone(p, "privileged observation not published")
        lab = self.s.wait(self.s.labels, r.obs.step_id)
        self.assertIsNotNone(lab, "teacher did not label the reset observation")
        self.assertEqual(len(lab.probs), 4)
        self.assertAlmostEqual(sum(lab.probs), 1.0, places=4)
        # Same seed, same first observation.
        r2 = self.s.reset_srv(seed=7)
        self.assertEqual(list(r2.obs.data), list(r.obs.data))
        self.assertEqual(r2.obs.step_id, r.obs.step_id + 1)

    def test_command_steps_and_bad_commands_are_rejected(self):
        r = self.s.reset_srv(seed=3)
        sid = r.obs.step_id
        for bad in ([(sid + 5, [1.0])], [(sid, [1.0, 2.0])], [(sid, [float("nan")])], [(sid, [7.0])],
                    [(sid, [0.5])], [(sid, [])]):
            for step_id, action in bad:
                self.s.send(step_id, action)
        time.sleep(0.5)
        self.assertIsNone(self.s.wait(self.s.results, sid, timeout=0.3), "a bad command was executed")
        # The node is alive and steps on a valid command for the current id.
        self.s.send(sid, [1.0])
        res = self.s.wait(self.s.results, sid)
        self.assertIsNotNone(res, "valid command after bad ones did not step")
        self.assertEqual(res.step, 0)
        self.assertTrue(math.isfinite(res.reward))
        nxt = self.s.wait(self.s.obs, sid + 1)
        self.assertIsNotNone(nxt)
        self.assertEqual(nxt.step, 1)
        self.assertIsNotNone(self.s.wait(self.s.labels, sid + 1), "teacher did not label step 1")
        # The transition (what the learner waits for) is the same result and next observation.
        t = self.s.wait(self.s.transitions, sid)
        self.assertIsNotNone(t, "no transition for step id %d" % sid)
        self.assertEqual((t.result.step_id, t.result.reward, t.result.terminated, t.result.truncated),
                         (res.step_id, res.reward, res.terminated, res.truncated))
        self.assertEqual(t.observation.step_id, sid + 1)
        self.assertEqual(list(t.observation.data), list(nxt.data))
        # A second command for the same (now old) step id is refused.
        self.s.send(sid, [1.0])
        self.assertIsNone(self.s.wait(self.s.results, sid + 1, timeout=0.5))
        self.assertIsNone(self.s.wait(self.s.transitions, sid + 1, timeout=0.1))

    def test_teacher_labels_every_step_and_leads_to_the_goal(self):
        r = self.s.reset_srv(seed=11)
        sid, done, steps, success = r.obs.step_id, False, 0, False
        while not done and steps < 30:
            lab = self.s.wait(self.s.labels, sid)
            self.assertIsNotNone(lab, "no label for step id %d" % sid)
            a = max(range(4), key=lambda i: lab.probs[i])
            self.s.send(sid, [float(a)])
            res = self.s.wait(self.s.results, sid)
            self.assertIsNotNone(res, "no step result for step id %d" % sid)
            done, success = res.terminated or res.truncated, res.success
            nxt = self.s.wait(self.s.obs, sid + 1)
            self.assertIsNotNone(nxt)
            self.assertEqual(nxt.done, done)
            sid += 1
            steps += 1
        self.assertTrue(done)
        self.assertTrue(success, "following the oracle's argmax should reach the goal")
        self.assertIsNotNone(self.s.wait(self.s.labels, sid), "the final observation is labelled too")
        # After the end, commands are refused until reset.
        self.s.send(sid, [0.0])
        self.assertIsNone(self.s.wait(self.s.results, sid, timeout=0.5))

    def test_stalled_teacher_labels_a_whole_full_length_episode(self):
        # With deferred labels the learner runs up to one episode ahead of the teacher's labels, so
        # a teacher that gets no CPU for a while (a loaded machine) must queue a whole full-length
        # episode of observations: max_steps + 1 of them. /sim1/teacher has env.max_steps=400 (401
        # observations); a queue shorter than that drops the oldest, the episode's first steps.
        r = self.s.reset_srv(seed=5)
        template = self.s.wait(self.s.priv, r.obs.step_id)
        self.assertIsNotNone(template, "privileged observation not published")
        n, base = 401, 10 ** 9
        lock, labels = threading.Lock(), set()

        def on_label(m):
            with lock:
                labels.add(m.step_id)
        sub = rospy.Subscriber("/sim1/teacher/action", ActionDistribution, on_label, tcp_nodelay=True)
        pub = rospy.Publisher("/sim1/privileged/observation", EnvObservation, queue_size=2 * n)
        deadline = time.time() + 20
        while (pub.get_num_connections() == 0 or sub.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        pid = node_pid("/sim1/teacher")
        os.kill(pid, signal.SIGSTOP)
        try:
            for k in range(n):
                m = copy.deepcopy(template)
                m.header.stamp = rospy.Time.now()
                m.episode, m.episode_seed, m.step, m.step_id, m.done = 77, 123, k, base + k, k == n - 1
                pub.publish(m)
            time.sleep(1.0)  # everything sent while the teacher is stopped
        finally:
            os.kill(pid, signal.SIGCONT)
        deadline = time.time() + 15
        while time.time() < deadline:
            with lock:
                if len(labels) >= n:
                    break
            time.sleep(0.05)
        with lock:
            missing = sorted(set(range(base, base + n)) - labels)
        sub.unregister()
        pub.unregister()
        self.assertEqual(missing, [], "%d of %d observations not labelled (steps %s...)" %
                         (len(missing), n, [i - base for i in missing[:5]]))


if __name__ == "__main__":
    rostest.rosrun("tgrl", "sim_teacher_contract", Contract)
