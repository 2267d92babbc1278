# Label volume → closed, smooth, simplified meshes, and mesh files. Standard
# library, meshoptimizer and (for glTF's JSON) nlohmann-json only: no ITK, no OSG.
find_package(meshoptimizer REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
osteon_module(mesh BoneMeshing.cpp MarchingCubes.cpp KeepVolume.cpp MeshDistance.cpp MeshExport.cpp MeshFileCheck.cpp
              MeshFormats.cpp MeshMetrics.cpp MeshSmoothing.cpp OwnSide.cpp ReconstructionReport.cpp Simplification.cpp
              detail/MeshFileBytes.cpp detail/GlbFile.cpp detail/ObjFile.cpp detail/PlyFile.cpp detail/StlFile.cpp)
target_link_libraries(osteon_mesh PUBLIC osteon_common PRIVATE meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
