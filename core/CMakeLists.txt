add_subdirectory(common)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(phantom)
