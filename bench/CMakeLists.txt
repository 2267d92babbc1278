# Benchmarks: built with the project, never run as tests. Figures and protocols: docs/benchmarks.md.
find_package(benchmark REQUIRED)

add_executable(segmentation_bench SegmentationBench.cpp)
target_link_libraries(segmentation_bench PRIVATE osteon_segmentation osteon_phantom benchmark::benchmark osteon_warnings)

add_executable(mesh_bench MeshBench.cpp)
target_link_libraries(mesh_bench PRIVATE osteon_mesh osteon_segmentation osteon_phantom osteon_io benchmark::benchmark osteon_warnings)
target_compile_definitions(mesh_bench PRIVATE OSTEON_SHARED_DATA_DIR="${OSTEON_SHARED_DATA_DIR}")

# FclProximityPeer: FCL used directly, the peer the motions are measured against.
find_package(fcl 0.7 REQUIRED)
add_executable(collision_bench CollisionBench.cpp FclProximityPeer.cpp)
target_link_libraries(collision_bench PRIVATE osteon_collision osteon_mesh osteon_phantom osteon_segmentation osteon_io fcl
                                              benchmark::benchmark osteon_warnings)
target_compile_definitions(collision_bench PRIVATE OSTEON_SHARED_DATA_DIR="${OSTEON_SHARED_DATA_DIR}")

add_executable(labelling_bench LabellingBench.cpp)
target_link_libraries(labelling_bench PRIVATE osteon_labelling osteon_phantom benchmark::benchmark osteon_warnings)

add_executable(studio_bench StudioBench.cpp)
target_link_libraries(studio_bench PRIVATE osteon_studio_app osteon_phantom benchmark::benchmark osteon_warnings)

# Needs an X display: xvfb-run -a build/bench/studio_frame_bench
add_executable(studio_frame_bench StudioFrameBench.cpp)
target_link_libraries(studio_frame_bench PRIVATE osteon_studio_app osteon_phantom osteon_warnings)

# Dice over the shared labelled cases, per case and per data set (docs/segmentation.md).
add_executable(segmentation_population SegmentationPopulation.cpp)
target_link_libraries(segmentation_population PRIVATE osteon_evaluation osteon_segmentation osteon_warnings)
add_executable(segmentation_perturbations SegmentationPerturbations.cpp)
target_link_libraries(segmentation_perturbations PRIVATE osteon_evaluation osteon_segmentation nlohmann_json::nlohmann_json
                                                         osteon_warnings)
# Corrections until each bone is right, by a simulated user in a studio session (docs/benchmarks.md).
add_executable(click_budget ClickBudget.cpp)
target_link_libraries(click_budget PRIVATE osteon_evaluation CLI11::CLI11 nlohmann_json::nlohmann_json osteon_warnings)

# osteon view's frames while dragging against osgviewer's on the same bones (needs X; see the file's header).
add_executable(viewer_frame_bench ViewerFrameBench.cpp)
target_link_libraries(viewer_frame_bench PRIVATE osteon_viewer osteon_warnings)
