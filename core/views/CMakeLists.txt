# View sets Ξ: sources of gaze_core in core/views/.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

target_sources(gaze_core PRIVATE
  camera_frame.cpp
  view_set.cpp)
# Eigen appears in camera_frame.h (rotation matrices), hence PUBLIC.
target_link_libraries(gaze_core PUBLIC Eigen3::Eigen)
