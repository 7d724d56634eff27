<!-- n sim + teacher node pairs in namespaces sim0 .. sim{n-1} (includes itself for n > 1). -->
<launch>
  <arg name="n" doc="number of namespaces still to start"/>
  <arg name="config" doc="run YAML (env: and teacher: are read)"/>
  <arg name="mode" default="lockstep" doc="lockstep or realtime"/>
  <arg name="rate" default="25" doc="realtime rate in Hz"/>
  <arg name="poll_wait" default="0" doc="s the sim polls for the next command before blocking (0.002 helps a lockstep sim that has a core to itself; 0: block at once)"/>
  <arg name="overrides" default="" doc="space-separated key=value overrides"/>
  <group ns="$(eval 'sim' + str(int(arg('n')) - 1))">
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
  <include if="$(eval int(arg('n')) > 1)" file="$(find tgrl)/launch/include/sims.launch">
    <arg name="n" value="$(eval int(arg('n')) - 1)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="poll_wait" value="$(arg poll_wait)"/>
  </include>
</launch>
