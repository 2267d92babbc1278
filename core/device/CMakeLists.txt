# Tracker back-ends and head-tracked projection math. Standard library only.
osteon_module(device OffAxisProjection.cpp TrackerPackets.cpp)
target_link_libraries(osteon_device PUBLIC osteon_common)
