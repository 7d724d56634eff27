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
# value is refused with the key named.
add_test(NAME teacher_eval_tool COMMAND bash -c
  "set -e; t=$<TARGET_FILE:tgrl_teacher_eval>; c=${PROJECT_SOURCE_DIR}/config/lava_crossing/tsl.yaml; \
   $t --config $c --episodes 200 | grep -q 'success 1.0000'; \
   $t --config $c --episodes 200 teacher.slip=0.12 | grep -q 'success 0\\.[2-5]'; \
   ! $t --config $c teacher.slip=2 2>err.txt; grep -q 'teacher.slip' err.txt")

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
