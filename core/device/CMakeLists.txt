# The device layer: tracker back-ends, their packet parsers, and head-tracked
# projection math. Standard library and POSIX sockets only.
osteon_module(device DisplayConfig.cpp NetworkTracker.cpp OffAxisProjection.cpp SimulatedTracker.cpp TrackerPackets.cpp)
target_link_libraries(osteon_device PUBLIC osteon_common Threads::Threads)
