# tgrl_core: algorithms, networks, replay, trainer. No ROS, no MuJoCo.
# Public headers (include/) never include torch; only the src/ files that need it do, and they
# share one precompiled torch header so that each costs seconds, not ~20 s, on 2 cores.
add_library(tgrl_core_base STATIC
  src/config.cpp
  src/replay_buffer.cpp
  src/lagrange.cpp
  src/checkpoint.cpp
)
target_include_directories(tgrl_core_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tgrl_core_base PUBLIC yaml-cpp Eigen3::Eigen)
target_compile_options(tgrl_core_base PRIVATE -Wall -Wextra)
# resolve_data_path: shipped weights named by a relative path are found from any working directory
target_compile_definitions(tgrl_core_base PRIVATE TGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(tgrl_core STATIC
  src/networks.cpp
  src/guided_common.cpp
  src/guided_sac_discrete.cpp
  src/guided_sac_continuous.cpp
  src/cosil.cpp
  src/advisor.cpp
  src/pbrs.cpp
  src/policy_teacher.cpp
  src/algorithms.cpp
  src/trainer.cpp
)
target_include_directories(tgrl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tgrl_core PUBLIC tgrl_core_base PRIVATE ${TORCH_LIBRARIES})
target_compile_options(tgrl_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_precompile_headers(tgrl_core PRIVATE <torch/torch.h>)
