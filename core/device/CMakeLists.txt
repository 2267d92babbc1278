# The device layer: tracker back-ends (desktop, simulated, network) and the
# factory that opens one, their packet parsers, tracker timelines, and
# head-tracked projection math. Standard library and POSIX sockets only.
osteon_module(device DesktopTracker.cpp DisplayConfig.cpp HeadFollower.cpp NetworkTracker.cpp OffAxisProjection.cpp SimulatedTracker.cpp
              TrackerFactory.cpp TrackerPackets.cpp)
target_link_libraries(osteon_device PUBLIC osteon_common Threads::Threads)
