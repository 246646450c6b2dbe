add_subdirectory(io)
add_subdirectory(config)
add_subdirectory(pdr)
add_subdirectory(eval)
