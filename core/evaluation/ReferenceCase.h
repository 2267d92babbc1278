#pragma once
// A labelled case as the shared data sets lay them out: a folder with the CT
// (ct.nii.gz), its reference labels (labels.nii.gz or reference-labels.nii.gz),
// labels.tsv (value, name, bone yes/no) and seeds-interior.mrk.json (one point
// list per bone, named as in labels.tsv).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Statistics.h"
#include "common/Volume.h"

namespace osteon::evaluation {

struct ReferenceCase {
  std::string name;  // the folder's name
  CtVolume ct;
  Volume<int16_t> labels;            // reference values, as in labels.tsv, on the CT's grid
  std::map<std::string, int> value;  // by structure name
  std::map<int, bool> is_bone;       // by value
  std::vector<BoneSeeds> interior_seeds;
};

// Errors name the file and the problem.
Expected<ReferenceCase> readReferenceCase(const std::filesystem::path& folder);
// A case from its three files (the CT a DICOM folder or a volume file), without
// seeds; named after the CT.
Expected<ReferenceCase> readReferenceCase(const std::filesystem::path& ct_path,
                                          const std::filesystem::path& labels_path,
                                          const std::filesystem::path& table_path);

// The case folders under `path`: itself when it holds a CT, else its subfolders
// that do, sorted by name.
std::vector<std::filesystem::path> caseFolders(const std::filesystem::path& path);

// Dice of `label` in `out` against reference value `value`; 0 when both are empty.
double dice(const LabelImage& out, uint8_t label, const Volume<int16_t>& reference, int value);

// The share of labelled voxels that the reference gives to a structure that is not bone.
double nonBoneShare(const ReferenceCase& reference, const LabelImage& out);

// Each bone's Dice against the reference, by the bone's name in `table`; a
// bone the reference does not name is left out.
std::map<std::string, double> boneDice(const ReferenceCase& reference, const LabelledVolume& out);

using osteon::percentile;  // common/Statistics.h: the population's median and 10th percentile

}  // namespace osteon::evaluation
