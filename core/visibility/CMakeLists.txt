# Visibility engine: visible voxel sets of a region for each view (SPEC.md "Visible set").
find_package(TBB REQUIRED)
find_package(octomap REQUIRED)
target_sources(gaze_core PRIVATE
  region.cpp
  ray_camera.cpp
  visible_set.cpp
  projection_visible_set.cpp
  naive_visible_set.cpp)
target_include_directories(gaze_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gaze_core PUBLIC TBB::tbb ${OCTOMAP_LIBRARIES})
