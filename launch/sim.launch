<!-- One sim + teacher pair in namespace NS, e.g. on another machine for a learner elsewhere:
       export ROS_MASTER_URI=http://LEARNER_HOST:11311 ROS_HOSTNAME=$(hostname)
       roslaunch tgrl sim.launch ns:=sim1 -->
<launch>
  <arg name="ns" default="sim0" doc="namespace the learner lists in its namespaces"/>
  <arg name="env" default="tiger_door" doc="environment; selects config/ENV/"/>
  <arg name="algo" default="tgrl" doc="config file name (config/ENV/ALGO.yaml)"/>
  <arg name="config" default="$(find tgrl)/config/$(arg env)/$(arg algo).yaml" doc="run YAML (env: and teacher: are read); must match the learner's"/>
  <arg name="overrides" default="" doc="space-separated key=value overrides (as given to the learner)"/>
  <arg name="mode" default="lockstep" doc="lockstep or realtime"/>
  <arg name="rate" default="25" doc="realtime rate in Hz"/>
  <arg name="poll_wait" default="0" doc="s the sim polls for the next command before blocking (0.002 helps a lockstep sim that has a core to itself; 0: block at once)"/>
  <group ns="$(arg ns)">
    <node name="sim" pkg="tgrl" type="sim_node" required="true" output="screen">
      <param name="config" value="$(arg config)"/>
      <param name="overrides" value="$(arg overrides)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="poll_wait" type="double" value="$(arg poll_wait)"/>
    </node>
    <node name="teacher" pkg="tgrl" type="teacher_node" required="true" output="screen">
      <param name="config" value="$(arg config)"/>
      <param name="overrides" value="$(arg overrides)"/>
    </node>
  </group>
</launch>
