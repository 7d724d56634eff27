#!/usr/bin/env python3
"""rviz replay renders under Xvfb: waits for the hand topics (joint_states, tactile, pen/goal
poses, touch_markers), starts Xvfb (-fbdir: the screen is a file, in XWD format) and rviz with
rviz/replay.rviz in the sim's namespace, saves the screen as ~screenshot (PNG) and checks that it
is not one colour and that the pen (blue) and goal (green) markers are on it."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState
from tgrl.msg import TactileArray
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import xwd_image  # noqa: E402


def start_xvfb(fbdir):
    """Xvfb on the first free display from :90 (its socket up); returns (process, number)."""
    for n in range(90, 140):
        if os.path.exists('/tmp/.X%d-lock' % n):
            continue
        p = subprocess.Popen(['Xvfb', ':%d' % n, '-screen', '0', '800x600x24', '-fbdir', fbdir,
                              '-nolisten', 'tcp'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if p.poll() is not None or os.path.exists('/tmp/.X11-unix/X%d' % n):
                break
            time.sleep(0.1)
        if p.poll() is None and os.path.exists('/tmp/.X11-unix/X%d' % n):
            time.sleep(0.5)
            return p, str(n)
        if p.poll() is None:
            p.kill()
            p.wait()
    raise RuntimeError('no free X display in :90 .. :139')


def wait_for(topic, kind, timeout=30.0):
    return rospy.wait_for_message(topic, kind, timeout=timeout)


class RvizReplay(unittest.TestCase):
    def test_render(self):
        ns = rospy.get_param('~ns', '/sim0')
        js = wait_for(ns + '/joint_states', JointState)
        self.assertEqual(len(js.name), 24)
        self.assertEqual(len(js.position), 24)
        self.assertEqual(len(js.velocity), 24)
        self.assertTrue(js.name[0].startswith('rh_'))
        tac = wait_for(ns + '/tactile', TactileArray)
        self.assertEqual(len(tac.names), 92)
        self.assertEqual(len(tac.values), 92)
        self.assertEqual(len(tac.positions), 92)
        self.assertEqual(tac.header.frame_id, 'world')
        pen = wait_for(ns + '/privileged/pen_pose', PoseStamped)
        self.assertEqual(pen.header.frame_id, 'world')
        wait_for(ns + '/privileged/goal_pose', PoseStamped)
        wait_for(ns + '/touch_markers', MarkerArray)
        self.assertTrue(rospy.has_param(ns + '/robot_description'))

        fbdir = tempfile.mkdtemp(prefix='tgrl_xvfb_')
        xvfb = rviz = None
        try:
            xvfb, display = start_xvfb(fbdir)
            env = dict(os.environ, DISPLAY=':' + display)
            log_path = rospy.get_param('~screenshot') + '.rviz.log'
            shot = None
            # rviz under Xvfb occasionally dies while starting (Qt's xcb plugin, or an abort right
            # after the GL context); such a start is retried, up to 3 starts.
            for attempt in range(3):
                shot = None
                log = open(log_path, 'w')
                rviz = subprocess.Popen(['rviz', '-d', rospy.get_param('~rviz_config'), '__ns:=' + ns,
                                         '__name:=rviz_replay_test'], env=env, stdout=log, stderr=subprocess.STDOUT)
                deadline = time.time() + rospy.get_param('~render_timeout', 60.0)
                while time.time() < deadline:  # rviz renders within seconds under llvmpipe
                    time.sleep(3.0)
                    if rviz.poll() is not None:
                        break
                    w, h, rows = xwd_image.read_xwd(os.path.join(fbdir, 'Xvfb_screen0'))
                    blue = sum(1 for r in rows for (R, G, B) in r if B > 120 and B > R + 60 and B > G + 40)
                    green = sum(1 for r in rows for (R, G, B) in r if G > 100 and G > R + 40 and G > B + 40)
                    colours = len(set(px for r in rows for px in r))
                    shot = (w, h, rows, blue, green, colours)
                    if blue >= 30 and green >= 30:
                        break
                log.close()
                if rviz.poll() is None:
                    break
                with open(log_path) as f:
                    rospy.logwarn('rviz start %d exited with %s: %s', attempt + 1, rviz.returncode, f.read()[-500:])
            if rviz.poll() is not None:
                with open(log_path) as f:
                    self.fail('rviz exited with %s; its output (%s) ends:\n%s'
                              % (rviz.returncode, log_path, f.read()[-2000:]))
            self.assertIsNotNone(shot, 'no frame read')
            w, h, rows, blue, green, colours = shot
            path = rospy.get_param('~screenshot')
            xwd_image.save_png(path, w, h, rows)
            rospy.loginfo('screenshot %s: %dx%d, %d colours, %d pen (blue) and %d goal (green) pixels',
                          path, w, h, colours, blue, green)
            print('screenshot %s: %dx%d, %d colours, %d pen (blue), %d goal (green) pixels'
                  % (path, w, h, colours, blue, green))
            self.assertGreater(colours, 1, 'the screen is one colour')
            self.assertGreaterEqual(blue, 30, 'no pen marker on the screen')
            self.assertGreaterEqual(green, 30, 'no goal marker on the screen')
        finally:
            for p in (rviz, xvfb):
                if p is not None and p.poll() is None:
                    p.send_signal(signal.SIGINT if p is rviz else signal.SIGTERM)
                    try:
                        p.wait(timeout=10)
                    except subprocess.TimeoutExpired:
                        p.kill()
                        p.wait()
            shutil.rmtree(fbdir, ignore_errors=True)


if __name__ == '__main__':
    rospy.init_node('check_rviz_replay')
    rostest.rosrun('tgrl', 'rviz_replay', RvizReplay)
