add_subdirectory(mmvo)
