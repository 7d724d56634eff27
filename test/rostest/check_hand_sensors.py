#!/usr/bin/env python3
"""policy_node ~inputs:=sensors: its assembled student observation (~student_observation) equals
the sim's `observation` of the same stamp (HandPen's layout: 92 touch, 24 joints, 24 velocities,
20 previous action, 4 goal). Holding: every value; moving (the test commands the sim): every value
but the previous action (the policy has no snapshot, so its own previous action stays zero)."""
import math
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState
from tgrl.msg import Command, EnvObservation, TactileArray

PREV = slice(140, 160)


class HandSensors(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.sim, self.pol = {}, {}
        rospy.Subscriber('/sim0/observation', EnvObservation, self.keep, callback_args=self.sim, queue_size=100)
        rospy.Subscriber('/sim0/policy/student_observation', EnvObservation, self.keep, callback_args=self.pol, queue_size=100)
        self.cmd = rospy.Publisher('/sim0/command', Command, queue_size=10)
        self.bad_tactile = rospy.Publisher('/sim0/tactile', TactileArray, queue_size=10)
        self.bad_joints = rospy.Publisher('/sim0/joint_states', JointState, queue_size=10)

    def keep(self, msg, store):
        with self.lock:
            store[msg.header.stamp.to_nsec()] = list(msg.data)

    def matched(self):
        with self.lock:
            return [(self.sim[k], self.pol[k]) for k in sorted(set(self.sim) & set(self.pol))]

    def compare(self, pairs, skip_prev):
        for s, p in pairs:
            self.assertEqual(len(s), 164)
            self.assertEqual(len(p), 164)
            for i, (a, b) in enumerate(zip(s, p)):
                if skip_prev and PREV.start <= i < PREV.stop:
                    continue
                self.assertLessEqual(abs(a - b), 1e-6 * max(1.0, abs(a)), 'value %d: sim %r, policy %r' % (i, a, b))

    def wait_pairs(self, n, timeout=30.0):
        deadline = time.time() + timeout
        while time.time() < deadline and len(self.matched()) < n:
            time.sleep(0.1)
        pairs = self.matched()
        self.assertGreaterEqual(len(pairs), n, 'only %d observations with the same stamp' % len(pairs))
        return pairs

    def test_observation_matches(self):
        holding = self.wait_pairs(5)
        self.compare(holding, skip_prev=False)
        # malformed sensor messages: refused, the node keeps going
        bad = TactileArray(names=['x'], values=[float('nan')])
        bad.header.stamp = rospy.Time.now()
        js = JointState(name=['rh_WRJ2'], position=[0.0, 1.0])
        js.header.stamp = rospy.Time.now()
        for _ in range(3):
            self.bad_tactile.publish(bad)
            self.bad_joints.publish(js)
            time.sleep(0.05)
        with self.lock:
            self.sim.clear()
            self.pol.clear()
        t0 = time.time()
        deadline = t0 + 20.0
        while time.time() < deadline and len(self.matched()) < 15:
            t = time.time() - t0
            m = Command(step_id=2 ** 64 - 1, action=[0.7 * math.sin(3 * t + 0.4 * i) for i in range(20)])
            m.header.stamp = rospy.Time.now()
            self.cmd.publish(m)
            time.sleep(0.03)
        moving = self.wait_pairs(15)
        self.compare(moving, skip_prev=True)
        joints = [tuple(s[92:116]) for s, _ in moving]
        self.assertGreater(len(set(joints)), 5, 'the hand did not move')
        for _, p in moving:
            self.assertEqual(p[PREV], [0.0] * 20)


if __name__ == '__main__':
    rospy.init_node('check_hand_sensors')
    rostest.rosrun('tgrl', 'hand_policy_sensors', HandSensors)
