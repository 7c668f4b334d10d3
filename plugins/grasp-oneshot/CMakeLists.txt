# gaze.grasp.oneshot: Kopicki et al. (IJRR 2016) one-shot learned dexterous grasps (docs/grasping.md).
# gaze_grasp_oneshot_core holds the method (learning, densities, generation, output); the plugin,
# the learning tool, the tests and the bench link it. The optional lift check (lift_check.h) runs
# gaze.robot.sim's lift test, so the method links the simulated robot's MuJoCo model code.
add_library(gaze_grasp_oneshot_core STATIC
  surface_frame.cpp
  feature_cloud.cpp
  cloud_collision.cpp
  grasp_model.cpp
  learn.cpp
  configuration_model.cpp
  query_density.cpp
  grasp_objective.cpp
  generate.cpp
  grasp_output.cpp
  planner.cpp
  oneshot_options.cpp
  demonstration.cpp
  lift_check.cpp)
target_include_directories(gaze_grasp_oneshot_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_grasp_oneshot_core PUBLIC gaze_core gaze_core_grasp gaze_core_geometry gaze_robot_sim_model)
set_target_properties(gaze_grasp_oneshot_core PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(gaze_grasp_oneshot_core PUBLIC
  GAZE_ONESHOT_HANDS_DIR="${PROJECT_SOURCE_DIR}/data/hands"
  GAZE_ONESHOT_MODELS_DIR="${PROJECT_SOURCE_DIR}/data/grasp-models")

gaze_add_plugin(gaze_grasp_oneshot SOURCES grasp_oneshot_plugin.cpp LIBRARIES gaze_grasp_oneshot_core)

# Regenerates the shipped models (scripts/learn_grasp_models.py); a developer tool, not installed.
add_executable(gaze-oneshot-learn oneshot_learn_tool.cpp)
target_link_libraries(gaze-oneshot-learn PRIVATE gaze_grasp_oneshot_core)
set_target_properties(gaze-oneshot-learn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/grasp-models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gaze/grasp-models
        COMPONENT python FILES_MATCHING PATTERN "*.json" PATTERN "demos" EXCLUDE)
