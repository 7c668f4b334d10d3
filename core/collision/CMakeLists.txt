# Collision checks of grasp candidates through FCL (Debian's libfcl-dev 0.7): the hand against
# itself and against obstacle sets (points, voxels). A static library of its own, so only the grasp
# synthesizers that use it pull in FCL; no gaze header names an FCL type.
find_package(fcl 0.7 CONFIG REQUIRED)
add_library(gaze_core_collision STATIC hand_collision.cpp)
target_include_directories(gaze_core_collision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_core_collision PUBLIC gaze_core PRIVATE fcl)
set_target_properties(gaze_core_collision PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
