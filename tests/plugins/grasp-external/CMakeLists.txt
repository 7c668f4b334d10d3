if(NOT Python3_EXECUTABLE)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
endif()
target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_child_process.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_response.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_grasp_external_plugin.cpp)
target_link_libraries(gaze_core_tests PRIVATE gaze_grasp_external_model)
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_GRASP_EXTERNAL_PLUGIN="$<TARGET_FILE:gaze_grasp_external>"
  GAZE_TEST_PYTHON="${Python3_EXECUTABLE}"
  GAZE_TEST_EXTERNAL_PLANNER="${PROJECT_SOURCE_DIR}/docs/examples/external-planner/antipodal_planner.py")
add_dependencies(gaze_core_tests gaze_grasp_external)
