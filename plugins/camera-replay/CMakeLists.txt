# gaze.camera.replay: serves recorded frames (docs/replay.md). gaze_camera_replay_core holds the
# session reader (session.json, 16-bit PNG through libpng, raw float32, PCD through core/io) and
# the pose lookup; the plugin and the tests (tests/plugins/camera-replay) link it.
find_package(PNG REQUIRED)

add_library(gaze_camera_replay_core STATIC
  session.cpp
  png16_reader.cpp
  pose_distance.cpp
  recorded_frame.cpp
  replay_session.cpp)
target_include_directories(gaze_camera_replay_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_camera_replay_core PUBLIC gaze_plugin_sdk gaze_core_geometry PRIVATE PNG::PNG)
set_target_properties(gaze_camera_replay_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                      POSITION_INDEPENDENT_CODE ON)

gaze_add_plugin(gaze_camera_replay SOURCES camera_replay_plugin.cpp LIBRARIES gaze_camera_replay_core)
