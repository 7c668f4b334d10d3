# core/scene: the gaze.scene/1 parser, the placement, the shipped example scenes (data/scenes).
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_placement.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_meshes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_file.cpp)
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/data/scenes"
  GAZE_TEST_HANDS_DIR="${PROJECT_SOURCE_DIR}/data/hands")
