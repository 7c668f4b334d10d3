# The objects: triangle meshes, convex pieces and mass properties of the paper's 14 objects
# (procedural, seeded) and of meshes from OBJ/STL/PLY files (docs/objects.md). Part of
# gaze_core_geometry, so the simulator's plugins link them without PCL or OctoMap.
find_package(Eigen3 REQUIRED NO_MODULE)
target_sources(gaze_core_geometry PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_geometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_builder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_objects.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/voxel_boxes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_from_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_from_points.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cloud_surface.cpp)
# object_model.h and mesh_geometry.h use Eigen; mesh_file.cpp reads PLY through core/io.
target_link_libraries(gaze_core_geometry PUBLIC Eigen3::Eigen)
