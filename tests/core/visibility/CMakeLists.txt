# Visibility engine tests (core/visibility/).
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_visible_set.cpp)
