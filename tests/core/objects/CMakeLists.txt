# core/objects: paper objects, mesh files, object_from_mesh. Fixtures are written at test time in temp dirs.
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_geometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_objects.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_object_from_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_voxel_boxes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_object_from_points.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_cloud_surface.cpp)
