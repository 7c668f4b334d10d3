# The whole suite runs through CTest: C++ (GoogleTest), Python (unittest), conformance, install.
find_package(GTest REQUIRED)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
include(GoogleTest)

foreach(suite core plugins capi python fixtures conformance install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
