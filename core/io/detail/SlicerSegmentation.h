#pragma once
// Module-internal: the 3D Slicer segmentation header keys and colour-table text.

#include <string>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "detail/ImageFiles.h"

namespace osteon::io {

// Header keys for a single-layer .seg.nrrd holding `labels`.
MetaData segmentationMetaData(const LabelledVolume& labels);

// The label table described by a .seg.nrrd header; `file` names it in errors.
// Returns an empty table when the header has no Segment keys (a plain labelmap).
Expected<LabelTable> labelTableFromMetaData(const MetaData& metadata, const std::string& file);

// 3D Slicer colour table (.ctbl): "value name r g b a" lines, 0–255 channels.
std::string formatColorTable(const LabelTable& table);
Expected<LabelTable> parseColorTable(const std::string& text, const std::string& file);

}  // namespace osteon::io
