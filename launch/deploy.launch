<!-- Runs a trained student against a real-time sim (as it would run on a robot: the policy sees
     the student topics only). Example:
       roslaunch tgrl deploy.launch policy:=$PWD/runs/ros_tiger_door_tgrl/snapshot.tgrl -->
<launch>
  <arg name="env" default="tiger_door" doc="environment; selects config/ENV/"/>
  <arg name="algo" default="tgrl" doc="algorithm config the policy was trained with"/>
  <arg name="config" default="$(find tgrl)/config/$(arg env)/$(arg algo).yaml" doc="run YAML (env: and algo: are read)"/>
  <arg name="overrides" default="" doc="space-separated key=value overrides"/>
  <arg name="policy" default="$(optenv PWD /tmp)/runs/ros_$(arg env)_$(arg algo)/snapshot.tgrl" doc="snapshot.tgrl or checkpoint.tgrl to load"/>
  <arg name="rate" default="25" doc="control rate of the real-time sim in Hz"/>
  <arg name="seed" default="0" doc="seed of the sim's first episode (then +1 per episode)"/>
  <arg name="teacher" default="true" doc="also run the teacher node (labels for eval_bag.py agreement)"/>
  <arg name="inputs" default="observation" doc="policy inputs: observation (the sim's student observation) or sensors (hand_pen: joint_states + tactile + goal, as on a robot)"/>
  <arg name="record" default="false" doc="rosbag record of the step stream (and the hand topics for hand_pen)"/>
  <arg name="bag" default="$(optenv PWD /tmp)/deploy.bag" doc="bag path when record is true"/>

  <group ns="sim0">
    <node name="sim" pkg="tgrl" type="sim_node" required="true" output="screen">
      <param name="config" value="$(arg config)"/>
      <param name="overrides" value="$(arg overrides)"/>
      <param name="mode" value="realtime"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="seed" value="$(arg seed)"/>
    </node>
    <node if="$(arg teacher)" name="teacher" pkg="tgrl" type="teacher_node" output="screen">
      <param name="config" value="$(arg config)"/>
      <param name="overrides" value="$(arg overrides)"/>
    </node>
    <node name="policy" pkg="tgrl" type="policy_node" required="true" output="screen">
      <param name="config" value="$(arg config)"/>
      <param name="overrides" value="$(arg overrides)"/>
      <param name="policy" value="$(arg policy)"/>
      <param name="inputs" value="$(arg inputs)"/>
      <remap from="goal" to="privileged/goal_pose"/>
    </node>
  </group>
  <node if="$(arg record)" name="record" pkg="rosbag" type="record"
        args="-O $(arg bag) /sim0/observation /sim0/step_result /sim0/command /sim0/teacher/action /sim0/joint_states /sim0/tactile /sim0/privileged/pen_pose /sim0/privileged/goal_pose /tf"/>
</launch>
