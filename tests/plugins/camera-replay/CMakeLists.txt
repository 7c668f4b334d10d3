# gaze.camera.replay: the real plugin file through the host, on sessions the tests write.
find_package(ZLIB REQUIRED)
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_camera_replay_plugin.cpp)
target_link_libraries(gaze_core_tests PRIVATE gaze_camera_replay_core ZLIB::ZLIB)
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_CAMERA_REPLAY_PLUGIN="$<TARGET_FILE:gaze_camera_replay>")
add_dependencies(gaze_core_tests gaze_camera_replay)
