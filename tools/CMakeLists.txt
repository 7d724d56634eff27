# command-line tools

add_executable(tgrl_render tgrl_render.cpp)
target_link_libraries(tgrl_render tgrl_envs CLI11::CLI11)
