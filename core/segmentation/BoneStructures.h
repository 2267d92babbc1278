#pragma once
// The 3D method's bones before seeds: the filled bone mask cut at its thin
// contacts. Filled, a bone is thick and a contact between two bones (a joint
// bridged by partial volume, teeth meeting, a facet) is thin, so the watershed
// of the mask's distance map puts a basin in every thick part; two basins are
// one structure when the contact between them is nearly as deep as the
// shallower of them (the same bone narrowing), and two when it is much thinner
// (two bones touching). No depth in mm is fixed: a ratio holds at 0.35 mm and at 4 mm.

#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon::segmentation {

struct StructureOptions {
  // Two neighbouring basins join when the deepest point of the contact between
  // them is at least this fraction of the shallower basin's deepest point.
  double merge_ratio = 0.6;
};

struct BoneStructures {
  Volume<uint32_t> ids;  // 1..count inside the mask, 0 outside
  uint32_t count = 0;
};

BoneStructures boneStructures(const Volume<uint8_t>& filled_mask, const StructureOptions& options);

}  // namespace osteon::segmentation
