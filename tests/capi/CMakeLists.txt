# The ABI and API headers compile as C11 and C++17 with -Wall -Wextra -pedantic -Werror (set
# globally), and the C API works from a C program.
add_executable(capi_headers_c11 headers_c11.c)
set_target_properties(capi_headers_c11 PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(capi_headers_c11 PRIVATE gaze_abi)
add_test(NAME capi.headers-compile-as-c11 COMMAND capi_headers_c11)

add_executable(capi_headers_cxx17 headers_cxx17.cpp)
set_target_properties(capi_headers_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(capi_headers_cxx17 PRIVATE gaze_abi)
add_test(NAME capi.headers-compile-as-cxx17 COMMAND capi_headers_cxx17)

add_executable(capi_from_c capi_from_c.c)
set_target_properties(capi_from_c PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_link_libraries(capi_from_c PRIVATE gaze m)
add_dependencies(capi_from_c gaze_utility_random)
add_test(NAME capi.end-to-end-from-c COMMAND capi_from_c $<TARGET_FILE:gaze_utility_random>)
