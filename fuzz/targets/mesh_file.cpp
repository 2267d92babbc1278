// One mesh format's check (OSTEON_MESH_FORMAT, its name in mesh/MeshFormats.h),
// as `osteon view FOLDER` runs it before a reader sees the file. fuzz/CMakeLists.txt
// builds fuzz_mesh_NAME from this file for each fuzz/seeds/mesh_NAME/.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mesh/MeshFileCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::mesh::checkMeshBytes(std::string_view(reinterpret_cast<const char*>(data), size), OSTEON_MESH_FORMAT);
  return 0;
}
