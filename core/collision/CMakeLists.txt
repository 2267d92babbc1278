# The FCL adapter: distances, nearest points and overlapping triangles between
# bone meshes. FCL is private to this module (ProximityEngine.cpp, TrackedFront.*).
find_package(fcl 0.7 REQUIRED)
# TrackedFront.cpp traverses FCL's hierarchies with FCL's own rectangle and
# triangle distances, and ProximityEngine.cpp drives FCL's internal collision
# traversal (fcl::detail), which may change between releases;
# tests/collision/WarmStartedDistanceTest.cpp checks the distances against the
# public fcl::distance, ProximityEngineTest the crossings against fcl::collide.
if(fcl_VERSION VERSION_LESS 0.7 OR NOT fcl_VERSION VERSION_LESS 0.8)
  message(FATAL_ERROR "FCL ${fcl_VERSION}: the collision module uses FCL 0.7's internal traversal; "
                      "check it against this version (WarmStartedDistanceTest), then widen this range")
endif()
osteon_module(collision Penetration.cpp ProximityEngine.cpp ProximityWorker.cpp SignedDistanceField.cpp TrackedFront.cpp)
target_link_libraries(osteon_collision PUBLIC osteon_common PRIVATE fcl Threads::Threads)
