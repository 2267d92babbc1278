#pragma once
// Label volumes with bone names and colours:
//  - 3D Slicer segmentation files (.seg.nrrd): one label layer, Segment{i}_* header keys;
//  - NIfTI (.nii, .nii.gz) with a 3D Slicer colour table (.ctbl) beside it for the
//    names and colours, since NIfTI has no place for them;
//  - a plain .nrrd labelmap on reading (labels named label-N).

#include <filesystem>

#include "common/Expected.h"
#include "common/LabelTable.h"

namespace osteon::io {

// Refuses a file whose header claims more than max_voxels, before allocating. The
// table holds the labels the file declares and, as label-N, every other non-zero
// value in the image; it may be empty.
Expected<LabelledVolume> readLabelVolume(const std::filesystem::path& path, int64_t max_voxels = 400'000'000);

// Whether writeLabelVolume() can write this path, by its extension; lets a
// command refuse a bad output name before any long work.
Status checkLabelOutputPath(const std::filesystem::path& path);

// Writes through temporary files renamed into place when complete.
Status writeLabelVolume(const LabelledVolume& labels, const std::filesystem::path& path);

// The colour-table file that goes with a NIfTI label volume: knee.nii.gz → knee.ctbl.
std::filesystem::path colorTablePathFor(const std::filesystem::path& nifti_path);

}  // namespace osteon::io
