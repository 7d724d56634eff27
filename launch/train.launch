<!-- Trains a student through the ROS graph: sim + teacher nodes per namespace (sim0, sim1, ...)
     and one learner (the same Trainer as tgrl_train). Example:
       roslaunch tgrl train.launch env:=tiger_door overrides:="train.stop_at_target=true" -->
<launch>
  <arg name="env" default="tiger_door" doc="environment; selects config/ENV/"/>
  <arg name="algo" default="tgrl" doc="algorithm config (config/ENV/ALGO.yaml): tgrl, tsl, ..."/>
  <arg name="config" default="$(find tgrl)/config/$(arg env)/$(arg algo).yaml" doc="run YAML (seed, env, teacher, algo, train)"/>
  <arg name="overrides" default="" doc="space-separated key=value overrides for every node, e.g. 'train.stop_at_target=true train.env_steps=5000'"/>
  <arg name="num_sims" default="1" doc="number of sim + teacher namespaces (sim0 .. sim{n-1})"/>
  <arg name="mode" default="lockstep" doc="sim mode: lockstep (steps on the command for the current step id) or realtime"/>
  <arg name="out" default="$(optenv PWD /tmp)/runs/ros_$(arg env)_$(arg algo)" doc="learner output directory (absolute)"/>
  <arg name="seed" default="-1" doc="run seed (-1: the file's seed)"/>
  <arg name="resume" default="false" doc="continue from OUT/checkpoint.tgrl"/>
  <arg name="in_process" default="false" doc="true: the learner runs the envs in-process (no sim nodes)"/>
  <arg name="start_sims" default="true" doc="false: do not start sims here; they run elsewhere (launch/sim.launch)"/>
  <arg name="namespaces" default="" doc="sim namespaces to train from, e.g. 'sim0 sim1' (default: sim0 .. sim{num_sims-1})"/>
  <arg name="record" default="false" doc="rosbag record of the step stream (and for hand_pen joint_states, tactile, pen/goal poses, tf) into OUT/steps.bag"/>
  <arg name="wait_for_stats_subscribers" default="$(eval 1 if arg('record') else 0)" doc="the learner trains only once training_stats has this many subscribers (up to its ~connect_timeout), so they see every message (default: 1 with record:=true, so the bag has them all; else 0)"/>
  <arg name="step_timeout" default="5.0" doc="seconds the learner waits for a step result or a teacher label"/>
  <arg name="poll_wait" default="auto" doc="s the learner polls for each awaited step before blocking (cuts the VM's wake-up latency; costs a core while waiting); auto: 0.002 for one lockstep sim started here, else 0 (with two sims on 2 cores it slows collection); 0: block at once"/>
  <arg name="sim_poll_wait" default="0" doc="s each sim polls for its next command before blocking (default 0: measured slower on 2 cores, where the teacher needs the time)"/>
  <arg name="poll_s" value="$(eval (0.002 if arg('mode') == 'lockstep' and int(arg('num_sims')) == 1 and arg('start_sims') and not arg('in_process') else 0.0) if arg('poll_wait') == 'auto' else float(arg('poll_wait')))"/>
  <arg name="defer_labels" default="true" doc="true: the learner acts on each observation at once and collects the episode's teacher labels at its end (teacher off the critical path); false: it waits for each step's label"/>

  <include if="$(eval not arg('in_process') and arg('start_sims'))" file="$(find tgrl)/launch/include/sims.launch">
    <arg name="n" value="$(arg num_sims)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="poll_wait" value="$(arg sim_poll_wait)"/>
  </include>

  <node name="learner" pkg="tgrl" type="learner_node" required="true" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="overrides" value="$(arg overrides)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="in_process" value="$(arg in_process)"/>
    <param name="num_sims" value="$(arg num_sims)"/>
    <param name="namespaces" value="$(arg namespaces)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="wait_for_stats_subscribers" type="int" value="$(arg wait_for_stats_subscribers)"/>
    <param name="defer_labels" value="$(arg defer_labels)"/>
    <param name="poll_wait" type="double" value="$(arg poll_s)"/>
  </node>

  <!-- The prefix creates OUT first (the learner may not have yet). -->
  <node if="$(arg record)" name="record" pkg="rosbag" type="record"
        launch-prefix="bash -c 'mkdir -p $(arg out) &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'"
        args="-O $(arg out)/steps.bag -e '/sim[0-9]+/(observation|step_result|command|teacher/action|joint_states|tactile|privileged/(pen|goal)_pose)|/training_stats|/policy_snapshot|/tf'"/>
</launch>
