# The osteon executable: CLI subcommands over the core libraries, and the viewer.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgGA osgText osgUtil osgViewer)

# The viewer's own: event handling (mouse, keys, stylus), drag geometry, undo
# history, the device node, what it loads, and its run loop; the shared OSG
# parts are in the kit (osgkit/).
add_library(osteon_viewer STATIC viewer/BoneDrag.cpp viewer/BoneInteraction.cpp viewer/PlacementsSaving.cpp
                                 viewer/StylusInteraction.cpp viewer/TrackerNode.cpp
                                 viewer/ViewerInput.cpp viewer/ViewerRun.cpp)
target_include_directories(osteon_viewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/viewer")
target_link_libraries(osteon_viewer PUBLIC osteon_common osteon_editing osteon_formats osteon_io osteon_collision osteon_device osteon_mesh osteon_osgkit
                                    PRIVATE osteon_warnings)

# The studio's own: its window (the four views, Dear ImGui's panels, the mouse
# and keys, the worker that finds seeds and segments), the stereo seed view (the
# planes in 3D, the tracked stylus) and what they show; the
# session itself is core/studio. Dear ImGui is linked here only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(OpenGL REQUIRED)
find_package(Threads REQUIRED)
add_library(osteon_studio_app STATIC studio/BackgroundMesher.cpp studio/ImGuiLayer.cpp studio/SeedPointing.cpp
                                     studio/StereoSeedScene.cpp studio/StereoSeedWindow.cpp studio/SegmentationNotices.cpp studio/StudioController.cpp studio/WorkPlace.cpp
                                     studio/StudioInput.cpp studio/StudioPanels.cpp studio/StudioScene.cpp
                                     studio/StudioScreen.cpp studio/StudioView.cpp studio/StudioWindow.cpp
                                     studio/StylusSeedTool.cpp)
target_include_directories(osteon_studio_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/studio")
target_link_libraries(osteon_studio_app PUBLIC osteon_studio osteon_osgkit osteon_mesh osteon_device osteon_formats
                                        PRIVATE PkgConfig::IMGUI OpenGL::GL Threads::Threads osteon_warnings)

# Scene scripts' runs on the viewer's display (the run itself is core/scene): the
# bones they name, the window or headless loop, and the run's look over the bones.
add_library(osteon_scene_app STATIC scene/SceneBones.cpp scene/SceneWindow.cpp)
target_include_directories(osteon_scene_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/scene")
target_link_libraries(osteon_scene_app PUBLIC osteon_scene osteon_viewer osteon_osgkit osteon_phantom osteon_mesh
                                       PRIVATE osteon_warnings)

add_library(osteon_cli STATIC Command.cpp Console.cpp ConvertCommand.cpp DisplayOptions.cpp InfoCommand.cpp Parameters.cpp MeshCommand.cpp PhantomCommand.cpp ReportCommand.cpp RunCommand.cpp SegmentCommand.cpp StudioCommand.cpp
                              ViewCommand.cpp VolumeLoading.cpp)
target_include_directories(osteon_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(osteon_cli PRIVATE OSTEON_CONFIG_DIR="${OSTEON_CONFIG_DIR}")
target_link_libraries(osteon_cli PUBLIC osteon_common osteon_config osteon_formats osteon_io osteon_phantom osteon_segmentation osteon_studio osteon_studio_app osteon_scene_app osteon_mesh osteon_osgkit osteon_viewer CLI11::CLI11 nlohmann_json::nlohmann_json
                                 PRIVATE osteon_warnings)

add_executable(osteon main.cpp)
target_link_libraries(osteon PRIVATE osteon_cli osteon_warnings)
