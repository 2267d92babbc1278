# The device layer: tracker back-ends (desktop, simulated, network, SpaceMouse)
# and their table (TrackerBackends), the factory that opens one, the packet
# parsers, tracker timelines, and head-tracked projection math. Standard library,
# POSIX sockets, and libspnav (spacenavd's client library) for the SpaceMouse.
find_path(SPNAV_INCLUDE_DIR spnav.h REQUIRED)
find_library(SPNAV_LIBRARY spnav REQUIRED)
find_package(X11 REQUIRED)  # libspnav.a's X11 mode, linked in whether used or not
osteon_module(device DesktopTracker.cpp DisplayConfig.cpp HeadFollower.cpp NetworkTracker.cpp OffAxisProjection.cpp SimulatedTracker.cpp
              SpaceMouseTracker.cpp TrackerBackends.cpp TrackerFactory.cpp TrackerPackets.cpp)
# spnav.h brings Xlib's macros (Status, None, …): kept out of the unity batches.
set_source_files_properties(SpaceMouseTracker.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(osteon_device PRIVATE "${SPNAV_INCLUDE_DIR}")
target_link_libraries(osteon_device PUBLIC osteon_common Threads::Threads PRIVATE "${SPNAV_LIBRARY}" X11::X11)
