# Typed, range-checked parameters from YAML config files and command-line overrides.
osteon_module(config ParameterRegistry.cpp)
target_link_libraries(osteon_config PUBLIC osteon_common PRIVATE yaml-cpp)
