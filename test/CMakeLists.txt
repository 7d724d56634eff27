find_package(GTest REQUIRED)

# tgrl_envs: environments and teachers
add_executable(test_envs test_tiger_door.cpp)
target_link_libraries(test_envs tgrl_envs GTest::gtest_main)
add_test(NAME test_envs COMMAND test_envs)

# Lava Crossing and Memory (heading gridworlds), their oracles, egocentric views
add_executable(test_gridworlds test_gridworlds.cpp)
target_link_libraries(test_gridworlds tgrl_envs GTest::gtest_main)
add_test(NAME test_gridworlds COMMAND test_gridworlds)

# Shadow Hand model: URDF -> MJCF -> compiled mjModel (joints, actuators, touch, pen on the palm)
add_executable(test_hand_model test_hand_model.cpp)
target_link_libraries(test_hand_model tgrl_envs urdfdom::urdfdom_model GTest::gtest_main)
target_compile_definitions(test_hand_model PRIVATE TGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_hand_model COMMAND test_hand_model)
# urdf/shadow_hand.urdf is what scripts/gen_shadow_hand_urdf.py writes (no hand edits, no drift)
add_test(NAME shadow_hand_urdf_generated COMMAND bash -c
  "python3 ${PROJECT_SOURCE_DIR}/scripts/gen_shadow_hand_urdf.py --out ${CMAKE_CURRENT_BINARY_DIR}/shadow_hand.urdf >/dev/null && cmp ${CMAKE_CURRENT_BINARY_DIR}/shadow_hand.urdf ${PROJECT_SOURCE_DIR}/urdf/shadow_hand.urdf")

# hand_pen task: rotation distance, reset, determinism, bad actions, drop, time limit
add_executable(test_hand_pen test_hand_pen.cpp)
target_link_libraries(test_hand_pen tgrl_envs GTest::gtest_main)
add_test(NAME test_hand_pen COMMAND test_hand_pen)

add_executable(test_core test_core.cpp)
target_link_libraries(test_core tgrl_run GTest::gtest_main)
target_compile_definitions(test_core PRIVATE TGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_core COMMAND test_core)

# Baselines (COSIL, ADVISOR-off, PBRS): hand-computed rules, tiny batches, exact resume
add_executable(test_baselines test_baselines.cpp)
target_link_libraries(test_baselines tgrl_run GTest::gtest_main)
add_test(NAME test_baselines COMMAND test_baselines)

# Continuous (Box) learners and the policy-as-teacher loader (tgrl_core only)
add_executable(test_continuous test_continuous.cpp)
target_link_libraries(test_continuous tgrl_core GTest::gtest_main)
add_test(NAME test_continuous COMMAND test_continuous)

# tgrl_core/ and tgrl_envs/ must stay ROS-free (no ROS, message, tf or bag headers).
add_test(NAME no_ros_in_core COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_ros_includes.sh ${PROJECT_SOURCE_DIR})

# scripts/reproduce end to end: the `ci` suite (every method x every gridworld, tiny budgets),
# its tables and plots; fails unless every run finished. Then --verify: every run's recorded
# config equals its config file + overrides + seed, and a tampered run_info.yaml is caught.
add_test(NAME reproduce_ci COMMAND bash -c
  "set -e; r=${PROJECT_SOURCE_DIR}/scripts/reproduce; o=${CMAKE_CURRENT_BINARY_DIR}/reproduce_ci; \
   /usr/bin/python3 $r ci --out $o --clean --jobs 2 --bin $<TARGET_FILE:tgrl_train> --require-all; \
   n=$(/usr/bin/python3 $r ci --out $o --dry-run | tail -n 1 | cut -d' ' -f1); \
   /usr/bin/python3 $r ci --out $o --verify > verify.txt; \
   tail -n 1 verify.txt | grep -q \" $n run(s) checked, 0 with differences$\"; \
   f=$o/runs/lava_crossing/tgrl_li99/s0/run_info.yaml; sed -i 's/lambda_init: 99$/lambda_init: 98/' $f; \
   rc=0; /usr/bin/python3 $r ci --out $o --verify --filter tgrl_li99 > verify2.txt || rc=$?; test $rc -eq 1; \
   grep -q 'algo.lambda_init: expected 99, recorded 98' verify2.txt")

# --dry-run lists only what --filter selects, and a bad regex is refused.
add_test(NAME reproduce_dry_run_filter COMMAND bash -c
  "set -e; r=${PROJECT_SOURCE_DIR}/scripts/reproduce; \
   /usr/bin/python3 $r quick --dry-run --out /tmp/tgrl_dry --filter 'lava_crossing/(tgrl|tsl)/s0' > dry.txt; \
   test $(grep -c '^lava_crossing ' dry.txt) -eq 2; \
   tail -n 1 dry.txt | grep -q '^2 runs of '; \
   ! /usr/bin/python3 $r quick --dry-run --out /tmp/tgrl_dry --filter '(' 2>err.txt; grep -q -- '--filter' err.txt")

# tgrl_checkpoint: a stripped copy keeps everything but the buffer, and --resume continues from it
# (warning that the buffer is empty) to the new budget, updating again once the buffer refills; a file that is not a checkpoint is refused.
add_test(NAME checkpoint_tool COMMAND bash -c
  "set -e; rm -rf ck1 ck2 s.tgrl; mkdir ck2; t=$<TARGET_FILE:tgrl_train>; k=$<TARGET_FILE:tgrl_checkpoint>; \
   o='train.updates_per_iter=5 train.eval_episodes=5 train.final_eval_episodes=5 train.stop_at_target=false'; \
   $t --config ${PROJECT_SOURCE_DIR}/config/tiger_door/tgrl.yaml --out ck1 train.env_steps=300 $o > log1.txt; \
   $k info ck1/checkpoint.tgrl > info1.txt; grep -q '^buffer: ' info1.txt; \
   $k strip-buffer ck1/checkpoint.tgrl s.tgrl > info2.txt; cp s.tgrl ck2/checkpoint.tgrl; ! grep -q '^buffer: ' info2.txt; \
   grep -q '^algorithm: ' info2.txt; test $(stat -c %s s.tgrl) -lt $(stat -c %s ck1/checkpoint.tgrl); \
   n1=$(grep -o 'env_steps [0-9]*' info1.txt); test \"$n1\" = \"$(grep -o 'env_steps [0-9]*' info2.txt)\"; \
   $t --config ${PROJECT_SOURCE_DIR}/config/tiger_door/tgrl.yaml --out ck2 --resume train.env_steps=1000 $o > log2.txt 2>&1; \
   grep -q 'no replay buffer' log2.txt; grep -q 'resumed from' log2.txt; \
   test $(wc -l < ck2/metrics.csv) -gt $(wc -l < ck1/metrics.csv); \
   u1=$(tail -n 1 ck1/metrics.csv | cut -d, -f4); test $(tail -n 1 ck2/metrics.csv | cut -d, -f4) -gt $u1; \
   ! $k strip-buffer ck1/metrics.csv x.tgrl 2>err.txt; grep -q 'not a tgrl checkpoint' err.txt; \
   ! $k strip-buffer s.tgrl y.tgrl 2>err.txt; grep -q 'no buffer section' err.txt")

# tgrl_teacher_eval: the oracle acting on its own always succeeds; a slipping one does not; a bad
# value is refused with the key named. --compare: slip's labels keep the oracle's argmax on every
# state; the lava-committed mode's agree with it on a minority (~0.21); a bad value, or a key outside
# teacher.*, is refused.
add_test(NAME teacher_eval_tool COMMAND bash -c
  "set -e; t=$<TARGET_FILE:tgrl_teacher_eval>; c=${PROJECT_SOURCE_DIR}/config/lava_crossing/tsl.yaml; \
   $t --config $c --episodes 200 | grep -q 'success 1.0000'; \
   $t --config $c --episodes 200 teacher.slip=0.12 | grep -q 'success 0\\.[2-5]'; \
   ! $t --config $c teacher.slip=2 2>err.txt; grep -q 'teacher.slip' err.txt; \
   $t --config $c --episodes 50 --argmax --compare teacher.slip=0.3 | grep -q 'agree (most likely action) in 1.0000 of'; \
   $t --config $c --episodes 50 --argmax --compare teacher.success_rate=0 | grep -q 'agree (most likely action) in 0\\.[0-3]'; \
   ! $t --config $c --compare teacher.slip=2 2>err.txt; grep -q 'teacher.slip' err.txt; \
   ! $t --config $c --compare env.max_steps=10 2>err.txt; grep -q 'only teacher' err.txt")

# scripts/pick_policy: scores each kept policy_<env_steps>.pt (two shipped hand teachers here) on
# selection episodes, picks one, scores the pick on other episodes and writes pick.json; a folder
# without snapshots and equal seed bases are refused.
add_test(NAME pick_policy_tool COMMAND bash -c
  "set -e; rm -rf pk; mkdir pk; c=${PROJECT_SOURCE_DIR}/config/hand_pen; \
   cp $c/teacher_policy_v3.pt pk/policy_100.pt; cp $c/teacher_policy_v4.pt pk/policy_200.pt; \
   p=${PROJECT_SOURCE_DIR}/scripts/pick_policy; o='--config '$c'/tgrl.yaml --bin $<TARGET_FILE:tgrl_teacher_eval>'; \
   /usr/bin/python3 $p pk --episodes 3 --test-episodes 2 $o env.goal_max_angle=0.5 > out.txt; \
   grep -q '^| 100 | ' out.txt; grep -q '^| 200 | ' out.txt; grep -q '^test: success ' out.txt; \
   /usr/bin/python3 -c \"import json; d=json.load(open('pk/pick.json')); \
assert d['pick'] in ('policy_100.pt', 'policy_200.pt'), d; assert len(d['selection']) == 2; \
assert d['test']['episodes'] == 2 and d['test']['seed_base'] == 11000000, d; \
assert all(r['episodes'] == 3 and r['seed_base'] == 7000000 for r in d['selection']); \
assert d['overrides'] == ['env.goal_max_angle=0.5']\"; \
   mkdir -p empty; ! /usr/bin/python3 $p empty $o 2>err.txt; grep -q 'keep_policies' err.txt; \
   ! /usr/bin/python3 $p pk --pick-seed-base 5 --test-seed-base 5 $o 2>err.txt; grep -q 'must differ' err.txt")

# tgrl_eval: a run's final evaluation repeated from its policy.pt gives final_eval.json's numbers,
# one CSV row per episode; sampled episodes are the same from policy.pt, from policy.pt loaded
# into a learner of another seed (other initial weights) and from the checkpoint; a policy for
# another network, a missing file and a bad --seeds are refused with the reason; a hand policy
# loads into a learner with its observation and is refused by one without.
add_test(NAME eval_tool COMMAND bash -c
  "set -e; rm -rf ev1; t=$<TARGET_FILE:tgrl_train>; e=$<TARGET_FILE:tgrl_eval>; \
   $t --config ${PROJECT_SOURCE_DIR}/config/tiger_door/tgrl.yaml --out ev1 train.env_steps=600 \
      train.updates_per_iter=20 train.eval_episodes=3 train.final_eval_episodes=6 train.keep_policies=true > log.txt; \
   $e --run ev1 --csv ev.csv > out1.txt; \
   $e --run ev1 --sample --csv s1.csv > /dev/null; $e --run ev1 --sample --csv s2.csv seed=9 > /dev/null; \
   $e --run ev1 --sample --csv s3.csv --checkpoint ev1/checkpoint.tgrl > /dev/null; cmp s1.csv s2.csv; cmp s1.csv s3.csv; \
   p=$(ls ev1/policies | head -n 1); $e --run ev1 --policy ev1/policies/$p --seeds 5 --episodes 4 | grep -q '^episodes 4 '; \
   /usr/bin/python3 -c \"import json, csv, re; f=json.load(open('ev1/final_eval.json')); o=open('out1.txt').read(); \
m=re.search(r'^episodes (\\\\d+)  success ([0-9.]+)  mean_return (\\\\S+)  mean_length (\\\\S+)', o); assert m, o; \
assert int(m.group(1)) == f['episodes'] == 6, (o, f); assert abs(float(m.group(2)) - f['success_rate']) < 1e-4, (o, f); \
assert abs(float(m.group(3)) - f['mean_return']) < 1e-3 * max(1, abs(f['mean_return'])), (o, f); \
assert abs(float(m.group(4)) - f['mean_length']) < 1e-3 * f['mean_length'], (o, f); \
rows=list(csv.DictReader(open('ev.csv'))); assert len(rows) == 6, rows; \
assert [int(r['seed']) for r in rows] == [2000000011 + i for i in range(6)], rows; \
assert all(r['outcome'] in ('success', 'terminal', 'time_limit') for r in rows), rows; \
assert all(len(r['actions']) == int(r['length']) and set(r['actions']) <= set('0123') for r in rows), rows; \
assert sum(r['outcome'] == 'success' for r in rows) == round(6 * f['success_rate']); \
assert len(list(csv.DictReader(open('s1.csv')))) == 6\"; \
   ! $e --run ev1 algo.net.lstm=64 2>err.txt; grep -q \"policy file 'ev1/policy.pt': made for another network\" err.txt; \
   ! $e --run ev1 --policy ev1/nothing.pt 2>err.txt; grep -q 'nothing.pt.*does not exist' err.txt; \
   ! $e --run ev1 --seeds 12x 2>err.txt; grep -q -- '--seeds' err.txt; \
   h=${PROJECT_SOURCE_DIR}/config/hand_pen; \
   ! $e --config $h/tgrl.yaml --policy $h/teacher_policy_v4.pt 2>err.txt; grep -q 'saved for observations of shape' err.txt; \
   $e --config $h/teacher.yaml --policy $h/teacher_policy_v4.pt --episodes 2 | grep -q '^episodes 2 '")

# scripts/episode_loops.py on a hand-made tgrl_eval CSV: a left-right oscillation after 4 steps,
# one action forever, a short episode that cannot show a loop, a success left out by --outcome.
add_test(NAME episode_loops_script COMMAND bash -c
  "set -e; a=$(printf '01%.0s' $(seq 40)); b=$(printf '2%.0s' $(seq 70)); \
   printf 'episode,seed,outcome,return,length,agreement,actions\\n0,10,time_limit,-1,84,0,0120%s\\n1,11,time_limit,-1,70,0,%s\\n2,12,time_limit,-1,8,0,01211111\\n3,13,success,5,3,0,222\\n' $a $b > loops.csv; \
   /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/episode_loops.py loops.csv > loops.txt; \
   grep -qx 'episode 0 seed 10 time_limit length 84: period 2 from step 4' loops.txt; \
   grep -qx 'episode 1 seed 11 time_limit length 70: period 1 from step 0' loops.txt; \
   grep -qx 'episode 2 seed 12 time_limit length 8: no loop' loops.txt; \
   tail -n 1 loops.txt | grep -qx '3 episodes (time_limit), 2 loop (period: 1 x 1, 1 x 2)'")
