# The FCL adapter: distances, nearest points and overlapping triangles between
# bone meshes. FCL is private to this module, in ProximityEngine.cpp only.
find_package(fcl 0.7 REQUIRED)
osteon_module(collision ProximityEngine.cpp ProximityWorker.cpp)
target_link_libraries(osteon_collision PUBLIC osteon_common PRIVATE fcl Threads::Threads)
