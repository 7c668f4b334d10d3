# Hand model and swept volume tests (core/hand/).
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_hand_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_swept_volume.cpp)
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_HAND_FILE="${PROJECT_SOURCE_DIR}/data/hands/dlr_hit2_like.json")
