add_subdirectory(io)
add_subdirectory(config)
