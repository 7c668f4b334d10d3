add_subdirectory(sdk)
add_subdirectory(utility-random)
add_subdirectory(utility-information-gain)
