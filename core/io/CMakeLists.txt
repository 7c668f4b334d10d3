# File formats of the world model: OctoMap .bt/.ot (Λ) and PCD/PLY point clouds (Γ, views).
# Our own validating readers; OctoMap parses only bytes the validator accepted (docs/file-formats.md).
find_package(octomap REQUIRED)

# io_detail.cpp and point_cloud_file.cpp are in gaze_core_geometry (core/CMakeLists.txt): no OctoMap.
target_sources(gaze_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/octree_file_check.cpp)
target_include_directories(gaze_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gaze_core PUBLIC ${OCTOMAP_LIBRARIES})
