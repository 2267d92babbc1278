# The FCL adapter: distances, nearest points and overlapping triangles between
# bone meshes. FCL is private to this module: only its .cpp files and detail/
# (TrackedFront, CrossingSearch) include it; tests/boundaries probes the public headers.
find_package(fcl 0.7 REQUIRED)
# detail/TrackedFront.cpp and detail/CrossingSearch.cpp traverse FCL's hierarchies themselves
# with FCL's rectangle, box and triangle tests (some in fcl::detail), which may
# change between releases; tests/collision/WarmStartedDistanceTest.cpp checks
# the distances against the public fcl::distance and the crossings against
# fcl::collide.
if(fcl_VERSION VERSION_LESS 0.7 OR NOT fcl_VERSION VERSION_LESS 0.8)
  message(FATAL_ERROR "FCL ${fcl_VERSION}: the collision module uses FCL 0.7's internal traversal; "
                      "check it against this version (WarmStartedDistanceTest), then widen this range")
endif()
osteon_module(collision Penetration.cpp ProximityEngine.cpp ProximityWorker.cpp SignedDistanceField.cpp
              detail/CrossingSearch.cpp detail/TrackedFront.cpp)
target_link_libraries(osteon_collision PUBLIC osteon_common PRIVATE fcl Threads::Threads)
