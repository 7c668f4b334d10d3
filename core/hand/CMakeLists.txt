# The hand: description file, forward kinematics, collision primitives, swept volume Λ_c (SPEC.md Alg. 4).
find_package(TBB REQUIRED)
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
target_sources(gaze_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/hand_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/swept_volume.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/naive_swept_volume.cpp)
# naive_swept_volume.h names octomap::OcTree; hand_model.h uses Eigen.
target_include_directories(gaze_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(gaze_core PUBLIC ${OCTOMAP_LIBRARIES} TBB::tbb Eigen3::Eigen)
# The row-interval batches vectorise (SSE2) once sqrt may skip errno and the compiler may evaluate
# both sides of a select. Neither flag changes a computed value (no reassociation or contraction),
# so membership tests stay bit-identical to the naive reference compiled without them.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/swept_volume.cpp TARGET_DIRECTORY gaze_core
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
