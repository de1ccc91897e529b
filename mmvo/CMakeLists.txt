add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(frontend)
add_subdirectory(eval)
