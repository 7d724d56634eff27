# tgrl_core: algorithms, networks, replay, trainer. No ROS, no MuJoCo.
# Headers under include/ do not include torch; only src/*.cpp do (a precompiled header keeps
# those translation units cheap on 2 cores).
add_library(tgrl_core_base STATIC
  src/config.cpp
)
target_include_directories(tgrl_core_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tgrl_core_base PUBLIC yaml-cpp Eigen3::Eigen)
target_compile_options(tgrl_core_base PRIVATE -Wall -Wextra)
