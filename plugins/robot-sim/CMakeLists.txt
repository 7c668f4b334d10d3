# The simulated robot's model code (MuJoCo 2.2, Debian's libmujoco-dev). The hand's MJCF comes from
# the same gaze.hand/1 file the core plans with; the lift test (lift_scene, lift_test) builds on this.
find_package(mujoco 2.2 CONFIG REQUIRED)
add_library(gaze_robot_sim_model STATIC hand_mjcf.cpp lift_scene.cpp lift_test.cpp)
target_link_libraries(gaze_robot_sim_model PUBLIC gaze_core mujoco::mujoco)
set_target_properties(gaze_robot_sim_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# gaze.robot.sim: the robot component (the lift test, a workspace reachability check).
gaze_add_plugin(gaze_robot_sim SOURCES robot_sim_plugin.cpp LIBRARIES gaze_robot_sim_model gaze_core_geometry)
target_include_directories(gaze_robot_sim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gaze_robot_sim PRIVATE GAZE_ROBOT_SIM_HAND_FILE="${PROJECT_SOURCE_DIR}/data/hands/dlr_hit2_like.json")
