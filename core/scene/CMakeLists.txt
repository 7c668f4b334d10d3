# The scene (gaze.scene/1, docs/scene.md): table, object to grasp, placement, static meshes, camera
# and hand, shared by the simulated camera and robot. Part of gaze_core_geometry (no PCL, no OctoMap).
target_sources(gaze_core_geometry PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/placement.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_meshes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_object.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_camera.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file.cpp)
