# The osteon executable: CLI subcommands over the core libraries.
add_library(osteon_cli STATIC Command.cpp Console.cpp ConvertCommand.cpp InfoCommand.cpp Parameters.cpp MeshCommand.cpp PhantomCommand.cpp ReportCommand.cpp SegmentCommand.cpp
                              VolumeLoading.cpp)
target_include_directories(osteon_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(osteon_cli PRIVATE OSTEON_CONFIG_DIR="${OSTEON_CONFIG_DIR}")
target_link_libraries(osteon_cli PUBLIC osteon_common osteon_config osteon_io osteon_phantom osteon_segmentation osteon_mesh osteon_osgbridge CLI11::CLI11 nlohmann_json::nlohmann_json
                                 PRIVATE osteon_warnings)

add_executable(osteon main.cpp)
target_link_libraries(osteon PRIVATE osteon_cli osteon_warnings)
