#include "evaluation/ReferenceCase.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "formats/MarkupsJson.h"
#include "io/VolumeIO.h"

namespace osteon::evaluation {
namespace {

Status readLabelTable(const std::filesystem::path& path, ReferenceCase& r) {
  std::ifstream tsv(path);
  if (!tsv) return badInput(path.string() + ": cannot be read");
  std::string line;
  std::getline(tsv, line);  // header
  while (std::getline(tsv, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    int value = 0;
    std::string name, bone;
    if (!(fields >> value >> name >> bone)) return badInput(path.string() + ": bad line '" + line + "'");
    r.value[name] = value;
    r.is_bone[value] = bone == "yes";
  }
  return {};
}

}  // namespace

Expected<ReferenceCase> readReferenceCase(const std::filesystem::path& ct_path,
                                          const std::filesystem::path& labels_path,
                                          const std::filesystem::path& table_path) {
  ReferenceCase r;
  r.name = ct_path.filename().string();
  auto ct = io::readCtVolume(ct_path);
  if (!ct) return ct.error();
  r.ct = std::move(ct->volume);
  auto labels = io::readCtVolume(labels_path);
  if (!labels) return labels.error();
  r.labels = std::move(labels->volume);
  if (r.labels.geometry.size != r.ct.geometry.size)
    return badInput(labels_path.string() + ": its grid differs from the CT's");
  if (Status s = readLabelTable(table_path, r); !s) return s.error();
  return r;
}

Expected<ReferenceCase> readReferenceCase(const std::filesystem::path& folder) {
  std::filesystem::path labels_path = folder / "labels.nii.gz";
  if (!std::filesystem::exists(labels_path)) labels_path = folder / "reference-labels.nii.gz";
  auto r = readReferenceCase(folder / "ct.nii.gz", labels_path, folder / "labels.tsv");
  if (!r) return r.error();
  r->name = folder.filename().string();
  auto seeds = formats::readSeeds(folder / "seeds-interior.mrk.json");
  if (!seeds) return seeds.error();
  r->interior_seeds = *seeds;
  return r;
}

std::vector<std::filesystem::path> caseFolders(const std::filesystem::path& path) {
  if (std::filesystem::exists(path / "ct.nii.gz")) return {path};
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(path, ec))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "ct.nii.gz")) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

double dice(const LabelImage& out, uint8_t label, const Volume<int16_t>& reference, int value) {
  int64_t a = 0, b = 0, both = 0;
  for (size_t v = 0; v < out.voxels.size(); ++v) {
    const bool x = out.voxels[v] == label, y = reference.voxels[v] == value;
    a += x, b += y, both += x && y;
  }
  return a + b == 0 ? 0 : 2.0 * static_cast<double>(both) / static_cast<double>(a + b);
}

double nonBoneShare(const ReferenceCase& r, const LabelImage& out) {
  int64_t labelled = 0, wrong = 0;
  for (size_t v = 0; v < out.voxels.size(); ++v) {
    if (out.voxels[v] == 0) continue;
    ++labelled;
    const int ref = r.labels.voxels[v];
    const auto bone = r.is_bone.find(ref);
    wrong += ref != 0 && bone != r.is_bone.end() && !bone->second;
  }
  return labelled == 0 ? 0 : static_cast<double>(wrong) / static_cast<double>(labelled);
}

std::map<std::string, double> boneDice(const ReferenceCase& r, const LabelledVolume& out) {
  std::map<std::string, double> d;
  for (const LabelInfo& info : out.table.labels) {
    const auto value = r.value.find(info.name);
    if (value != r.value.end()) d[info.name] = dice(out.image, info.value, r.labels, value->second);
  }
  return d;
}

}  // namespace osteon::evaluation
