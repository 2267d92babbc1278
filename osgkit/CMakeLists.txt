# The OSG kit: what the viewer, the studio and scene scripts share. Core meshes ↔
# OSG (the bone graph, meshes of any loaded model, .osgb/.osgt writing), the
# interactive bone graph and picking, the overlay and its font, screenshots, the
# display's windows and the head-tracked, stereo screen cameras. Included as
# "osgkit/…"; nothing here handles events of its own.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgGA osgText osgUtil osgViewer)

add_library(osteon_osgkit STATIC BonePicking.cpp BoneGraph.cpp BoneGraphFollower.cpp DesktopTrackerInput.cpp CachedOverlay.cpp DisplayWindows.cpp HeadTrackedDisplay.cpp Hud.cpp
                                 InteractiveBoneGraph.cpp NodeMeshes.cpp ScreenCapture.cpp SliceImages.cpp SliceQuads.cpp StylusModel.cpp ViewerFont.cpp)
osteon_public_headers(osteon_osgkit osgkit "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(osteon_osgkit SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osteon_osgkit PUBLIC osteon_common osteon_collision osteon_device osteon_editing osteon_mesh
                                           ${OPENSCENEGRAPH_LIBRARIES} PRIVATE osteon_warnings)
