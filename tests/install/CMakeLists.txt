# install.out_of_tree: `cmake --install` this build into a scratch prefix, then build and load the
# third-party example plugins against that prefix only (install_test.sh says what is checked).
# Needs a complete build (it installs it): run it after `cmake --build`.
find_program(GAZE_BASH bash REQUIRED)
find_package(Python3 COMPONENTS Interpreter QUIET)
set(_gaze_install_python "${Python3_EXECUTABLE}")
if(NOT _gaze_install_python)
  set(_gaze_install_python python3)
endif()

# A sanitized libgaze.so needs the sanitizer runtime in the program that loads it: the example
# plugins and the C program are built with the same flags then.
set(_gaze_install_sanitize "")
if(GAZE_SANITIZE)
  list(JOIN GAZE_SANITIZER_FLAGS " " _gaze_install_sanitize)
endif()

add_test(NAME install.out_of_tree
         COMMAND ${GAZE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/tests/install-work
                 ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION} ${_gaze_install_python}
                 "${_gaze_install_sanitize}")
set_tests_properties(install.out_of_tree PROPERTIES
  LABELS "install"
  TIMEOUT 600
  # It installs the whole build; nothing else may be rebuilding it meanwhile.
  RUN_SERIAL TRUE)
