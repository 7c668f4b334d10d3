# gaze.camera.sim: the simulated depth camera (SIMULATION.md "Depth camera", docs/camera.md).
# gaze_camera_sim_core holds the scene, the Embree ray caster and the noise model; the plugin, the
# tests (tests/plugins/camera-sim) and bench_camera link it. Embree is used only in depth_renderer.cpp.
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB REQUIRED)

add_library(gaze_camera_sim_core STATIC
  pose_math.cpp
  shapes.cpp
  scene.cpp
  depth_renderer.cpp
  noise_model.cpp
  sim_camera.cpp)
target_include_directories(gaze_camera_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_camera_sim_core PUBLIC gaze_abi gaze_core_geometry nlohmann_json::nlohmann_json PRIVATE embree TBB::tbb)
set_target_properties(gaze_camera_sim_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

gaze_add_plugin(gaze_camera_sim SOURCES camera_sim_plugin.cpp LIBRARIES gaze_camera_sim_core)
