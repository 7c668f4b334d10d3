add_subdirectory(sdk)
add_subdirectory(utility-random)
