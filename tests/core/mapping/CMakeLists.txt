# Mapping tests: dense integration vs the OctoMap of record and vs OcTree::insertPointCloud.
target_sources(gaze_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_dense_integrator.cpp)
