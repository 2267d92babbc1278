// OBJ files, through the checks `osteon view FOLDER` runs before osgDB reads them.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mesh/MeshFileCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::mesh::checkMeshBytes(std::string_view(reinterpret_cast<const char*>(data), size),
                                     osteon::mesh::MeshFormat::Obj);
  return 0;
}
