<!-- Replays a bag of a hand_pen sim (joint_states, tactile, privileged pen/goal poses, tf) in rviz:
     the hand (robot_state_publisher from urdf/shadow_hand.urdf), the pen and goal capsules and the
     touch readings as coloured spheres (scripts/touch_markers.py). Record one with e.g.
       roslaunch tgrl train.launch env:=hand_pen record:=true    (-> OUT/steps.bag)
     then
       roslaunch tgrl replay.launch bag:=$PWD/runs/ros_hand_pen_tgrl/steps.bag -->
<launch>
  <arg name="bag" doc="bag file to replay (absolute path); required"/>
  <arg name="rate" default="1.0" doc="playback rate factor (rosbag play -r); a lockstep training bag runs ~10x faster than the 25 Hz control rate (hand_pen ~230 steps/s), so use ~0.1 to watch it in real time (at 1.0 the touch spheres and the hand are drawn from different steps)"/>
  <arg name="ns" default="sim0" doc="namespace of the sim whose topics the bag holds"/>
  <arg name="loop" default="false" doc="true: replay the bag in a loop"/>
  <arg name="start" default="0" doc="seconds into the bag to start from (rosbag play -s)"/>
  <arg name="rviz" default="true" doc="false: no rviz (markers and tf only)"/>
  <arg name="rviz_config" default="$(find tgrl)/rviz/replay.rviz" doc="rviz configuration"/>
  <arg name="urdf" default="$(find tgrl)/urdf/shadow_hand.urdf" doc="hand URDF for robot_state_publisher"/>

  <param name="/use_sim_time" value="true"/>
  <node unless="$(arg loop)" name="play" pkg="rosbag" type="play" output="screen"
        args="--clock -d 2 -s $(arg start) -r $(arg rate) $(arg bag)"/>
  <node if="$(arg loop)" name="play" pkg="rosbag" type="play" output="screen"
        args="--clock -d 2 -l -s $(arg start) -r $(arg rate) $(arg bag)"/>
  <group ns="$(arg ns)">
    <param name="robot_description" textfile="$(arg urdf)"/>
    <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
    <node name="touch_markers" pkg="tgrl" type="touch_markers.py"/>
    <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(arg rviz_config)"/>
  </group>
</launch>
