# gaze.camera.sim: the library (renderer, noise model, scene config) and the real plugin file
# through the host.
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_depth_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_noise_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_description.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_camera_sim_plugin.cpp)
target_link_libraries(gaze_core_tests PRIVATE gaze_camera_sim_core)
target_include_directories(gaze_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_CAMERA_SIM_PLUGIN="$<TARGET_FILE:gaze_camera_sim>")
add_dependencies(gaze_core_tests gaze_camera_sim)
