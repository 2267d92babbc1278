#include "labelling/LabelEditor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/DistanceTransform.h"
#include "common/FaceNeighbours.h"

namespace osteon::labelling {
namespace {

std::string boneNames(const LabelTable& table) {
  std::string names;
  for (const LabelInfo& l : table.labels) names += (names.empty() ? "" : ", ") + l.name;
  return names.empty() ? "none" : names;
}

// The change that writes `after` into the given voxels (sorted, unique).
VoxelChange changeOf(const LabelImage& image, const std::vector<int64_t>& voxels, uint8_t after) {
  VoxelChange change(after);
  for (int64_t v : voxels) change.add(v, image.voxels[static_cast<size_t>(v)]);
  return change;
}

// Face-connected pieces of the voxels set in `mask`: a piece id (from 1) per
// voxel, 0 elsewhere; `sizes` gets each piece's voxel count (sizes[0] unused).
std::vector<uint32_t> piecesOf(const Volume<uint8_t>& mask, std::vector<int64_t>& sizes) {
  std::vector<uint32_t> piece(mask.voxels.size(), 0);
  sizes.assign(1, 0);
  std::vector<int64_t> queue;
  for (size_t s = 0; s < mask.voxels.size(); ++s) {
    if (!mask.voxels[s] || piece[s]) continue;
    const auto id = static_cast<uint32_t>(sizes.size());
    piece[s] = id;
    queue.assign(1, static_cast<int64_t>(s));
    for (size_t n = 0; n < queue.size(); ++n)
      forEachFaceNeighbour(mask.geometry, queue[n], [&](int64_t q, int) {
        const auto u = static_cast<size_t>(q);
        if (mask.voxels[u] && !piece[u]) piece[u] = id, queue.push_back(q);
      });
    sizes.push_back(static_cast<int64_t>(queue.size()));
  }
  return piece;
}

// Distance from p to the segment ab, in the plane (2D).
double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

}  // namespace

size_t LabelEditor::Step::bytes() const {
  size_t change_bytes = 0;
  for (const VoxelChange& c : changes) change_bytes += c.bytes();
  return sizeof(*this) + name.capacity() + change_bytes +
         (table_before ? table_before->labels.size() * sizeof(LabelInfo) : 0) +
         (table_after ? table_after->labels.size() * sizeof(LabelInfo) : 0);
}

LabelEditor::LabelEditor(LabelledVolume labels) : labels_(std::move(labels)) {}

Expected<const LabelInfo*> LabelEditor::bone(const std::string& name) const {
  if (const LabelInfo* l = labels_.table.findByName(name)) return l;
  return badInput("no bone named '" + name + "' (the bones are: " + boneNames(labels_.table) + ")");
}

std::string LabelEditor::describe(const std::string& what, int64_t voxels) const {
  return what + ", " + withThousands(voxels) + (voxels == 1 ? " voxel" : " voxels");
}

int64_t LabelEditor::Step::voxels() const {
  int64_t n = 0;
  for (const VoxelChange& c : changes) n += c.voxelCount();
  return n;
}

EditSummary LabelEditor::record(Step step) {
  const EditSummary summary{step.name, step.voxels()};
  if (summary.voxels == 0 && !step.table_after) return summary;  // nothing changed: no step
  for (VoxelChange& c : step.changes) c.shrinkToFit();
  done_.push_back(std::move(step));
  undone_.clear();
  ++version_;
  return summary;
}

void LabelEditor::apply(const Step& step) {
  for (const VoxelChange& c : step.changes) c.apply(labels_.image);
  if (step.table_after) labels_.table = *step.table_after;
  ++version_;
}

void LabelEditor::revert(const Step& step) {
  for (auto c = step.changes.rbegin(); c != step.changes.rend(); ++c) c->revert(labels_.image);
  if (step.table_before) labels_.table = *step.table_before;
  ++version_;
}

Expected<EditSummary> LabelEditor::addBone(const std::string& name, std::optional<Rgb> colour) {
  if (name.empty()) return badInput("a new bone needs a name");
  if (labels_.table.findByName(name)) return badInput("there is a bone named '" + name + "' already");
  int value = 1;
  while (value < 256 && labels_.table.findByValue(static_cast<uint8_t>(value))) ++value;
  if (value == 256) return badInput("no label value is free for '" + name + "': 255 bones are the most");
  Step step;
  step.name = "add bone " + name;
  step.table_before = labels_.table;
  LabelTable table = labels_.table;
  table.labels.push_back({static_cast<uint8_t>(value), name, colour.value_or(defaultLabelColor(value - 1))});
  std::sort(table.labels.begin(), table.labels.end(),
            [](const LabelInfo& a, const LabelInfo& b) { return a.value < b.value; });
  step.table_after = table;
  labels_.table = std::move(table);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::paint(const BrushStroke& stroke, const std::string& bone_name,
                                         const VoxelMask& mask) {
  auto target = bone(bone_name);
  if (!target) return target.error();
  if (!(stroke.radius_mm > 0)) return badInput("paint: the brush radius must be positive");
  std::vector<int64_t> voxels = voxelsUnder(labels_.image.geometry, stroke);
  if (mask.holds)
    voxels.erase(std::remove_if(voxels.begin(), voxels.end(), [&](int64_t v) { return !mask.holds(v); }), voxels.end());
  Step step{"", {changeOf(labels_.image, voxels, (*target)->value)}, {}, {}};
  step.name = describe("paint " + bone_name + (mask.holds ? " " + mask.name : std::string()), step.voxels());
  step.changes.front().apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::erase(const BrushStroke& stroke, const std::string& only_bone) {
  uint8_t only = 0;
  if (!only_bone.empty()) {
    auto target = bone(only_bone);
    if (!target) return target.error();
    only = (*target)->value;
  }
  if (!(stroke.radius_mm > 0)) return badInput("erase: the brush radius must be positive");
  std::vector<int64_t> voxels = voxelsUnder(labels_.image.geometry, stroke);
  if (only)
    voxels.erase(std::remove_if(voxels.begin(), voxels.end(),
                                [&](int64_t v) { return labels_.image.voxels[static_cast<size_t>(v)] != only; }),
                 voxels.end());
  Step step{"", {changeOf(labels_.image, voxels, 0)}, {}, {}};
  step.name = describe(only_bone.empty() ? "erase" : "erase " + only_bone, step.voxels());
  step.changes.front().apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::assignPiece(const Vec3& at_lps_mm, const std::string& bone_name) {
  auto target = bone(bone_name);
  if (!target) return target.error();
  const LabelImage& image = labels_.image;
  const VolumeGeometry& g = image.geometry;
  const Index3 at = nearestVoxel(g, at_lps_mm);
  if (!g.contains(at)) return badInput("assign: the point lies outside the volume");
  const int64_t seed = g.offset(at[0], at[1], at[2]);
  const uint8_t value = image.voxels[static_cast<size_t>(seed)];
  if (value == 0) return badInput("assign: no bone at that point (background)");
  const LabelInfo* from = labels_.table.findByValue(value);
  const std::string from_name = from ? from->name : "label-" + std::to_string(value);
  std::vector<int64_t> piece{seed};
  std::vector<uint8_t> seen(image.voxels.size(), 0);
  seen[static_cast<size_t>(seed)] = 1;
  for (size_t n = 0; n < piece.size(); ++n)
    forEachFaceNeighbour(g, piece[n], [&](int64_t q, int) {
      const auto u = static_cast<size_t>(q);
      if (!seen[u] && image.voxels[u] == value) seen[u] = 1, piece.push_back(q);
    });
  std::sort(piece.begin(), piece.end());
  Step step{"", {changeOf(image, piece, (*target)->value)}, {}, {}};
  step.name = describe("give a piece of " + from_name + " to " + bone_name, step.voxels());
  step.changes.front().apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::merge(const std::string& from_name, const std::string& into_name) {
  auto from = bone(from_name);
  if (!from) return from.error();
  auto into = bone(into_name);
  if (!into) return into.error();
  if (*from == *into) return badInput("merge: '" + from_name + "' cannot be merged into itself");
  const uint8_t from_value = (*from)->value;
  std::vector<int64_t> voxels;
  for (size_t v = 0; v < labels_.image.voxels.size(); ++v)
    if (labels_.image.voxels[v] == from_value) voxels.push_back(static_cast<int64_t>(v));
  Step step{"", {changeOf(labels_.image, voxels, (*into)->value)}, labels_.table, {}};
  step.name = describe("merge " + from_name + " into " + into_name, step.voxels());
  LabelTable table = labels_.table;
  table.labels.erase(std::remove_if(table.labels.begin(), table.labels.end(),
                                    [&](const LabelInfo& l) { return l.value == from_value; }),
                     table.labels.end());
  table.tags.erase(from_value);
  step.table_after = table;
  step.changes.front().apply(labels_.image);
  labels_.table = std::move(table);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::replaceBone(const std::string& bone_name, const std::vector<uint8_t>& inside,
                                               const std::string& what) {
  auto target = bone(bone_name);
  if (!target) return target.error();
  if (inside.size() != labels_.image.voxels.size())
    return badInput("replace " + bone_name + ": the new voxels are not on the labels' grid");
  const uint8_t value = (*target)->value;
  std::vector<int64_t> gained, lost;
  for (size_t v = 0; v < inside.size(); ++v) {
    const uint8_t now = labels_.image.voxels[v];
    if (inside[v] && now == 0) gained.push_back(static_cast<int64_t>(v));
    if (!inside[v] && now == value) lost.push_back(static_cast<int64_t>(v));
  }
  Step step{"", {changeOf(labels_.image, gained, value), changeOf(labels_.image, lost, 0)}, {}, {}};
  step.name = what + ": " + withThousands(static_cast<long long>(gained.size())) + " voxels gained, " +
              withThousands(static_cast<long long>(lost.size())) + " lost";
  for (const VoxelChange& c : step.changes) c.apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::margin(const std::string& bone_name, double margin_mm) {
  auto target = bone(bone_name);
  if (!target) return target.error();
  if (margin_mm == 0) return badInput("margin " + bone_name + ": give a margin other than 0 mm");
  const LabelImage& image = labels_.image;
  const VolumeGeometry& g = image.geometry;
  const uint8_t value = (*target)->value;
  IndexBox bone_box;
  for (size_t v = 0; v < image.voxels.size(); ++v)
    if (image.voxels[v] == value) bone_box.include(g.indexOf(static_cast<int64_t>(v)));
  if (bone_box.empty()) return badInput("margin " + bone_name + ": it has no voxels");
  // The bone's box with room for the margin and one voxel more, where the distances are taken.
  Index3 room;
  for (int a = 0; a < 3; ++a) room[a] = static_cast<int64_t>(std::ceil(std::abs(margin_mm) / g.spacing_mm[a])) + 1;
  const IndexBox box = bone_box.grownBy(room).clippedTo(g);
  VolumeGeometry local;
  local.spacing_mm = g.spacing_mm;
  local.size = box.extent();
  const bool grow = margin_mm > 0;
  Volume<uint8_t> inside(local, 0);  // growing: what is not the bone (the distance is to the bone)
  for (int64_t k = 0; k < local.size[2]; ++k)
    for (int64_t j = 0; j < local.size[1]; ++j)
      for (int64_t i = 0; i < local.size[0]; ++i)
        inside.at(i, j, k) = (image.at(box.lo[0] + i, box.lo[1] + j, box.lo[2] + k) == value) != grow;
  const std::vector<float> distance2 = squaredDistanceToOutside(inside);
  const double reach2 = margin_mm * margin_mm;
  std::vector<int64_t> changed;
  for (int64_t k = 0; k < local.size[2]; ++k)
    for (int64_t j = 0; j < local.size[1]; ++j)
      for (int64_t i = 0; i < local.size[0]; ++i) {
        const int64_t v = g.offset(box.lo[0] + i, box.lo[1] + j, box.lo[2] + k);
        const float d2 = distance2[static_cast<size_t>(local.offset(i, j, k))];
        if (d2 == 0 || d2 > reach2) continue;
        if (!grow || image.voxels[static_cast<size_t>(v)] == 0) changed.push_back(v);  // growing: background only
      }
  Step step{"", {changeOf(image, changed, grow ? value : 0)}, {}, {}};
  char amount[32];
  std::snprintf(amount, sizeof amount, "%+g mm", margin_mm);
  step.name = "margin " + bone_name + " " + amount + ": " + withThousands(static_cast<long long>(changed.size())) +
              " voxels " + (grow ? "gained" : "lost");
  step.changes.front().apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::split(const std::string& bone_name, const Vec3& cut_from, const Vec3& cut_to,
                                         int slice_axis, const std::string& new_bone) {
  auto target = bone(bone_name);
  if (!target) return target.error();
  if (slice_axis < 0 || slice_axis > 2) return badInput("split: the slice axis must be 0, 1 or 2");
  if (new_bone.empty() || labels_.table.findByName(new_bone))
    return badInput("split: the new bone needs a name no bone has ('" + new_bone + "')");
  const LabelImage& image = labels_.image;
  const VolumeGeometry& g = image.geometry;
  // The cut in index space, in the slice's two in-plane axes u and v.
  const int u = (slice_axis + 1) % 3, v = (slice_axis + 2) % 3;
  const Vec3 a = g.lpsToIndex(cut_from), b = g.lpsToIndex(cut_to);
  const double su = g.spacing_mm[u], sv = g.spacing_mm[v];
  if (std::hypot((b[u] - a[u]) * su, (b[v] - a[v]) * sv) < std::max(su, sv))
    return badInput("split: the cut is shorter than a voxel");
  // Any face step across the cut has one end within half a voxel of it, so the
  // cut's voxels wall the two sides apart.
  const double half = 0.5 * std::max(su, sv);
  const uint8_t value = (*target)->value;
  // The bone and its pieces are found in the bone's box only.
  IndexBox box;
  for (size_t s = 0; s < image.voxels.size(); ++s)
    if (image.voxels[s] == value) box.include(g.indexOf(static_cast<int64_t>(s)));
  if (box.empty()) return badInput("split: " + bone_name + " has no voxels");
  VolumeGeometry local;
  for (int axis = 0; axis < 3; ++axis) local.size[axis] = box.hi[axis] - box.lo[axis] + 1;
  Volume<uint8_t> rest(local);  // the bone's voxels off the cut
  for (int64_t k = 0; k < local.size[2]; ++k)
    for (int64_t j = 0; j < local.size[1]; ++j)
      for (int64_t i = 0; i < local.size[0]; ++i) {
        const Index3 p{box.lo[0] + i, box.lo[1] + j, box.lo[2] + k};
        if (image.at(p[0], p[1], p[2]) != value) continue;
        rest.at(i, j, k) = distanceToSegment(p[u] * su, p[v] * sv, a[u] * su, a[v] * sv, b[u] * su, b[v] * sv) > half;
      }
  std::vector<int64_t> sizes;
  const std::vector<uint32_t> piece = piecesOf(rest, sizes);
  if (sizes.size() < 3)
    return badInput("split: the cut does not separate " + bone_name + ": draw it across the whole bone");
  const auto largest = static_cast<uint32_t>(std::max_element(sizes.begin() + 1, sizes.end()) - sizes.begin());
  auto added = addBone(new_bone);  // recorded below as part of this one step
  if (!added) return added.error();
  Step add_step = std::move(done_.back());
  done_.pop_back();
  std::vector<int64_t> voxels;
  for (size_t s = 0; s < piece.size(); ++s)
    if (piece[s] && piece[s] != largest) {
      const Index3 p = local.indexOf(static_cast<int64_t>(s));
      voxels.push_back(g.offset(box.lo[0] + p[0], box.lo[1] + p[1], box.lo[2] + p[2]));
    }
  std::sort(voxels.begin(), voxels.end());
  Step step{"",
            {changeOf(image, voxels, labels_.table.findByName(new_bone)->value)},
            add_step.table_before,
            add_step.table_after};
  step.name = describe("split " + new_bone + " from " + bone_name, step.voxels());
  step.changes.front().apply(labels_.image);
  return record(std::move(step));
}

Expected<EditSummary> LabelEditor::replaceAll(LabelledVolume labels, const std::string& what) {
  if (!labels.image.geometry.sameGrid(labels_.image.geometry) ||
      labels.image.voxels.size() != labels_.image.voxels.size())
    return badInput(what + ": the labels are not on this volume's grid");
  std::map<uint8_t, VoxelChange> by_value;  // one change per value written, offsets in order
  for (size_t v = 0; v < labels.image.voxels.size(); ++v) {
    const uint8_t now = labels_.image.voxels[v], next = labels.image.voxels[v];
    if (now != next) by_value.try_emplace(next, next).first->second.add(static_cast<int64_t>(v), now);
  }
  Step step{"", {}, labels_.table, labels.table};
  for (auto& [value, change] : by_value) step.changes.push_back(std::move(change));
  step.name = describe(what, step.voxels());
  labels_ = std::move(labels);
  return record(std::move(step));
}

std::optional<std::string> LabelEditor::nextUndo() const {
  return done_.empty() ? std::nullopt : std::optional<std::string>(done_.back().name);
}

std::optional<std::string> LabelEditor::nextRedo() const {
  return undone_.empty() ? std::nullopt : std::optional<std::string>(undone_.back().name);
}

void LabelEditor::forgetRedo() { undone_.clear(); }

bool LabelEditor::undo() {
  if (done_.empty()) return false;
  revert(done_.back());
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return true;
}

bool LabelEditor::redo() {
  if (undone_.empty()) return false;
  apply(undone_.back());
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return true;
}

std::vector<std::string> LabelEditor::historyNames() const {
  std::vector<std::string> names;
  for (const Step& s : done_) names.push_back(s.name);
  return names;
}

size_t LabelEditor::historyBytes() const {
  size_t bytes = 0;
  for (const Step& s : done_) bytes += s.bytes();
  for (const Step& s : undone_) bytes += s.bytes();
  return bytes;
}

}  // namespace osteon::labelling
