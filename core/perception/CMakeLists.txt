# Perception: the object cloud Γ (SPEC.md Eq. 1), table plane and object cluster with PCL.
# PCL stays private: only pcl_steps.cpp includes it, and no header of gaze names a PCL type.
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree sample_consensus segmentation features)

target_sources(gaze_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/perception_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/object_cloud.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quadric_curvature.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pcl_steps.cpp)

# PCL's include dirs and definitions on pcl_steps.cpp alone, the dirs as -isystem so PCL's warnings
# do not meet -Werror; every other gaze_core compile line stays as it was. PCL_DEFINITIONS is empty
# for Debian's PCL 1.13; anything that would tune code to the build machine (-march=native and the
# like) is filtered out so that builds stay reproducible.
set(GAZE_PCL_COMPILE_OPTIONS ${PCL_DEFINITIONS})
list(FILTER GAZE_PCL_COMPILE_OPTIONS EXCLUDE REGEX "^-m(arch|tune|cpu)=|^-m(sse|avx|fma)|^-f(openmp|fast-math)")
set(GAZE_PCL_INCLUDE_DIRS ${PCL_INCLUDE_DIRS})
list(REMOVE_DUPLICATES GAZE_PCL_INCLUDE_DIRS)
foreach(dir ${GAZE_PCL_INCLUDE_DIRS})
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    list(APPEND GAZE_PCL_COMPILE_OPTIONS -isystem ${dir})
  endif()
endforeach()
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/pcl_steps.cpp TARGET_DIRECTORY gaze_core APPEND PROPERTY
             COMPILE_OPTIONS ${GAZE_PCL_COMPILE_OPTIONS})

# Only the PCL libraries used, linked by file. Not ${PCL_LIBRARIES} nor the imported targets: Debian's
# pcl_features target lists ~35 VTK targets in its link interface (libpcl_features.so needs none of
# them), which would put VTK and Qt include dirs and definitions on every gaze_core compile line and
# VTK on every link. gaze_core is static: these files still reach libgaze.so and the executables.
set(GAZE_PCL_LIBRARY_FILES)
foreach(component common search kdtree sample_consensus segmentation features)
  get_target_property(file pcl_${component} LOCATION)
  if(NOT file)
    message(FATAL_ERROR "PCL: no library file for pcl_${component}")
  endif()
  list(APPEND GAZE_PCL_LIBRARY_FILES ${file})
endforeach()
target_link_libraries(gaze_core PRIVATE ${GAZE_PCL_LIBRARY_FILES})

# Under ASan, Eigen replaces malloc by its own aligned allocator (Memory.h tests __SANITIZE_ADDRESS__),
# but PCL's libraries were built without ASan: a PointCloud resized inside PCL and freed in our code
# (or the reverse) is then a bad free. glibc's malloc is 16-byte aligned, all Eigen needs without AVX.
if(GAZE_SANITIZE)
  target_compile_definitions(gaze_core PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
