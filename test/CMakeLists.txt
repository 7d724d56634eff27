find_package(GTest REQUIRED)

# tgrl_envs: environments and teachers
add_executable(test_envs test_tiger_door.cpp)
target_link_libraries(test_envs tgrl_envs GTest::gtest_main)
add_test(NAME test_envs COMMAND test_envs)
