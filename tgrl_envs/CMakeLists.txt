# tgrl_envs: environments and teachers (MuJoCo + urdfdom for the hand, later). No ROS.
add_library(tgrl_envs STATIC
  src/registry.cpp
  src/tiger_door.cpp
  src/gridworld.cpp
  src/lava_crossing.cpp
  src/memory.cpp
  src/png.cpp
  src/hand_model.cpp
  src/hand_pen.cpp
)
target_include_directories(tgrl_envs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tgrl_envs PUBLIC tgrl_core_base PNG::PNG mujoco::mujoco urdfdom::urdfdom_model
                                PRIVATE tgrl_core)  # tgrl_core: load_policy_teacher (trained teachers)
# default_hand_urdf_path(): <source dir>/urdf/shadow_hand.urdf unless $TGRL_URDF is set
target_compile_definitions(tgrl_envs PRIVATE TGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(tgrl_envs PRIVATE -Wall -Wextra)
