# Mapping: the occupancy map Λ (OctoMap of record + dense mirror) and scan integration.
find_package(octomap REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

target_sources(gaze_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_to_cloud.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scan_volume.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/near_field.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/octree_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense_integrator.cpp)
# dense_integrator.h names octomap::OcTree, so OctoMap is part of gaze_core's interface.
target_include_directories(gaze_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gaze_core PUBLIC ${OCTOMAP_LIBRARIES} TBB::tbb Eigen3::Eigen)
