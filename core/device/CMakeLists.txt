# The device layer: tracker back-ends, their packet parsers and timelines, and
# head-tracked projection math. No OSG; nlohmann_json for timelines.
osteon_module(device NetworkTracker.cpp OffAxisProjection.cpp SimulatedTracker.cpp TrackerPackets.cpp)
target_link_libraries(osteon_device PUBLIC osteon_common Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
