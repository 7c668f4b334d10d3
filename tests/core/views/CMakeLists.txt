# Tests of core/views/.
target_sources(gaze_core_tests PRIVATE
  test_view_set.cpp)
