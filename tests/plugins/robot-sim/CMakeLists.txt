find_package(mujoco 2.2 CONFIG REQUIRED)
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_hand_mjcf.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_lift_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_robot_sim_plugin.cpp)
target_link_libraries(gaze_core_tests PRIVATE gaze_robot_sim_model mujoco::mujoco)
target_compile_definitions(gaze_core_tests PRIVATE GAZE_TEST_ROBOT_SIM_PLUGIN="$<TARGET_FILE:gaze_robot_sim>")
add_dependencies(gaze_core_tests gaze_robot_sim)
# The camera and the robot from one scene file (tests/plugins/robot-sim/test_scene_agreement.cpp).
target_sources(gaze_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_agreement.cpp)
