# Command-line tools and the run assembly shared with the ROS learner node.
add_library(tgrl_run STATIC run_setup.cpp)
target_include_directories(tgrl_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tgrl_run PUBLIC tgrl_core tgrl_envs)

add_executable(tgrl_train tgrl_train.cpp)
target_link_libraries(tgrl_train tgrl_run CLI11::CLI11)

add_executable(tgrl_render tgrl_render.cpp)
target_link_libraries(tgrl_render tgrl_envs CLI11::CLI11)

add_executable(tgrl_bench tgrl_bench.cpp)
target_link_libraries(tgrl_bench tgrl_core CLI11::CLI11)

# Shadow Hand: dump the generated MJCF (for `simulate`); raw mj_step speed of the compiled model.
add_executable(tgrl_hand_mjcf tgrl_hand_mjcf.cpp)
target_link_libraries(tgrl_hand_mjcf tgrl_envs CLI11::CLI11)

add_executable(tgrl_bench_mujoco tgrl_bench_mujoco.cpp)
target_link_libraries(tgrl_bench_mujoco tgrl_envs CLI11::CLI11)

# hand_pen env control steps/s vs raw mj_step x substeps on the same model (ratio printed last)
add_executable(tgrl_bench_env tgrl_bench_env.cpp)
target_link_libraries(tgrl_bench_env tgrl_envs CLI11::CLI11)

# A run config's teacher acting on its own (sub-optimal teacher knobs are measured with it).
add_executable(tgrl_teacher_eval tgrl_teacher_eval.cpp)
target_link_libraries(tgrl_teacher_eval tgrl_envs CLI11::CLI11)

# A saved student policy evaluated again (a run's final evaluation, or other seeds / sampled
# actions), with one row per episode.
add_executable(tgrl_eval tgrl_eval.cpp)
target_link_libraries(tgrl_eval tgrl_run CLI11::CLI11)

# A checkpoint's sections and counters; a copy without the replay buffer to move a run between machines.
add_executable(tgrl_checkpoint tgrl_checkpoint.cpp)
target_link_libraries(tgrl_checkpoint tgrl_core CLI11::CLI11)
