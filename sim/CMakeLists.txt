add_subdirectory(scenario)
add_subdirectory(texture)
add_subdirectory(motion)
