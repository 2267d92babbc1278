# Label volume → closed, smooth, simplified meshes, and mesh files. Standard
# library and meshoptimizer only: no ITK, no OSG.
find_package(meshoptimizer REQUIRED)
osteon_module(mesh BoneMeshing.cpp MarchingCubes.cpp KeepVolume.cpp MeshDistance.cpp MeshExport.cpp MeshFileCheck.cpp MeshMetrics.cpp MeshSmoothing.cpp OwnSide.cpp
              ReconstructionReport.cpp Simplification.cpp)
target_link_libraries(osteon_mesh PUBLIC osteon_common PRIVATE meshoptimizer::meshoptimizer)
