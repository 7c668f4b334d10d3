# Perception tests (core/perception/): settings, the quadric curvature fit, and Γ on ray-cast views.
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_perception_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_quadric_curvature.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_object_cloud.cpp)
