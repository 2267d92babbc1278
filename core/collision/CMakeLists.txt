# The FCL adapter: distances, nearest points and overlapping triangles between
# bone meshes. FCL is private to this module, in ProximityEngine.cpp only.
find_package(fcl 0.7 REQUIRED)
# ProximityEngine.cpp drives FCL's internal distance traversal (fcl::detail),
# which may change between releases; tests/collision/WarmStartedDistanceTest.cpp
# checks it against the public fcl::distance.
if(fcl_VERSION VERSION_LESS 0.7 OR NOT fcl_VERSION VERSION_LESS 0.8)
  message(FATAL_ERROR "FCL ${fcl_VERSION}: ProximityEngine.cpp uses FCL 0.7's internal distance traversal; "
                      "check it against this version (WarmStartedDistanceTest), then widen this range")
endif()
osteon_module(collision Penetration.cpp ProximityEngine.cpp ProximityWorker.cpp SignedDistanceField.cpp)
target_link_libraries(osteon_collision PUBLIC osteon_common PRIVATE fcl Threads::Threads)
