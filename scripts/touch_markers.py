#!/usr/bin/env python3
"""Shadow Hand markers for rviz: the pen and the goal as capsules (a cylinder with two sphere
caps) from privileged/pen_pose and privileged/goal_pose, and one sphere per touch sensor from
`tactile` (TactileArray.positions, site centres in header.frame_id), coloured grey (no contact)
through yellow to red (log1p of the reading, saturating at ~max_force N).

Publishes `touch_markers` (visualization_msgs/MarkerArray). Private params: ~pen_radius (0.008 m),
~pen_half_length (0.1 m, the capsule's half cylinder length), ~max_force (5 N), ~sensor_size (0.007 m).
"""
import math

import rospy
from geometry_msgs.msg import Point, PoseStamped
from std_msgs.msg import ColorRGBA
from tgrl.msg import TactileArray
from visualization_msgs.msg import Marker, MarkerArray


def colour(value, max_force):
    """Grey for no contact, then yellow -> red with log1p(value) / log1p(max_force)."""
    if not (value > 0.0) or math.isnan(value):
        return ColorRGBA(0.6, 0.6, 0.6, 0.35)
    t = min(1.0, math.log1p(value) / math.log1p(max_force))
    return ColorRGBA(1.0, 1.0 - t, 0.0, 1.0)


class TouchMarkers:
    def __init__(self):
        self.radius = rospy.get_param('~pen_radius', 0.008)
        self.half = rospy.get_param('~pen_half_length', 0.1)
        self.max_force = rospy.get_param('~max_force', 5.0)
        self.size = rospy.get_param('~sensor_size', 0.007)
        self.pub = rospy.Publisher('touch_markers', MarkerArray, queue_size=10)
        rospy.Subscriber('tactile', TactileArray, self.on_tactile, queue_size=10)
        rospy.Subscriber('privileged/pen_pose', PoseStamped, self.on_pose, callback_args=('pen', ColorRGBA(0.1, 0.3, 0.95, 1.0)), queue_size=10)
        rospy.Subscriber('privileged/goal_pose', PoseStamped, self.on_pose, callback_args=('goal', ColorRGBA(0.1, 0.85, 0.2, 0.6)), queue_size=10)

    def on_pose(self, msg, args):
        ns, rgba = args
        out = MarkerArray()
        parts = [(Marker.CYLINDER, (0.0, 0.0, 0.0), (2 * self.radius, 2 * self.radius, 2 * self.half)),
                 (Marker.SPHERE, (0.0, 0.0, self.half), (2 * self.radius,) * 3),
                 (Marker.SPHERE, (0.0, 0.0, -self.half), (2 * self.radius,) * 3)]
        q = msg.pose.orientation
        for i, (kind, offset, scale) in enumerate(parts):
            m = Marker()
            m.header = msg.header
            m.ns, m.id, m.type, m.action = ns, i, kind, Marker.ADD
            m.pose.orientation = q
            # the caps sit on the pen's axis (its z) at +-half: rotate the offset by q
            p = rotate((q.w, q.x, q.y, q.z), offset)
            m.pose.position = Point(msg.pose.position.x + p[0], msg.pose.position.y + p[1], msg.pose.position.z + p[2])
            m.scale.x, m.scale.y, m.scale.z = scale
            m.color = rgba
            out.markers.append(m)
        self.pub.publish(out)

    def on_tactile(self, msg):
        if len(msg.positions) != len(msg.values):
            rospy.logwarn_throttle(5.0, 'tactile: %d positions for %d values; no touch markers'
                                   % (len(msg.positions), len(msg.values)))
            return
        m = Marker()
        m.header = msg.header
        m.ns, m.id, m.type, m.action = 'touch', 0, Marker.SPHERE_LIST, Marker.ADD
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = m.scale.z = self.size
        m.points = list(msg.positions)
        m.colors = [colour(v, self.max_force) for v in msg.values]
        self.pub.publish(MarkerArray(markers=[m]))


def rotate(q, v):
    """Rotates v by the unit quaternion q (w, x, y, z)."""
    w, x, y, z = q
    vx, vy, vz = v
    # t = 2 q_vec x v ; v' = v + w t + q_vec x t
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


if __name__ == '__main__':
    rospy.init_node('touch_markers')
    TouchMarkers()
    rospy.spin()
