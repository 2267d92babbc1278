#pragma once
// A studio script (.studio.json): the user's actions on a segmentation, in
// order. The studio's session records its log in this format, and
// `osteon studio --script` replays one, so a segmentation can be audited and
// repeated.
//
//   {"osteon_studio_script": 1,
//    "steps": [{"do": "find_seeds"},
//              {"do": "accept_near", "at_lps_mm": [12, -40, 310], "radius_mm": 8, "bone": "femur"},
//              {"do": "segment"},
//              {"do": "paint", "at_lps_mm": [10, -38, 300], "radius_mm": 3, "bone": "femur"},
//              {"do": "erase", "at_lps_mm": [10, -38, 300], "radius_mm": 2,
//               "path_lps_mm": [[12, -38, 300], [14, -37, 300]]},
//              {"do": "save_labels", "path": "knee.seg.nrrd"}]}
//
// Positions are LPS mm. Every step names its action with "do"; the keys each
// action takes are its row's (studioActionRows; docs/studio.md: the script format).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Vec3.h"
#include "labelling/BrushMasks.h"

namespace osteon::formats {

enum class StudioActionKind {
  FindSeeds,     // the automatic search: every slice's candidates
  AcceptNear,    // the seeds within radius_mm of at_lps_mm into `bone`
  DiscardNear,   // the seeds within radius_mm of at_lps_mm
  AcceptInBox,   // the candidates in the box with corners at_lps_mm and to_lps_mm into `bone`
  DiscardInBox,  // the seeds in the box with corners at_lps_mm and to_lps_mm
  AssignInBox,   // the candidates and accepted seeds in the box into `bone` (accepted ones move to it)
  AcceptGroup,   // the seed nearest at_lps_mm (within radius_mm) and the candidates connected to it into `bone`
  MoveSeed,      // the seed nearest at_lps_mm (within radius_mm) moved to to_lps_mm
  DeleteNear,    // the seeds within radius_mm of at_lps_mm deleted
  AddSeed,       // a seed at at_lps_mm, accepted into `bone`
  OpenSeeds,     // the seeds of a .mrk.json file, with their states
  Segment,       // the pipeline with the accepted seeds; when one bone's seeds changed since, that bone
                 // alone (unless `full`)
  Confidence,    // each voxel's and bone's confidence in the labels as the last segment left them
  AddBone,       // a new bone named `bone` (colour optional)
  Paint,         // a brush stroke of `bone`: at_lps_mm, radius_mm, shape, axis; and the brush masks it uses
  Erase,         // a brush stroke of background; of `bone` only when given
  AssignPiece,   // the connected piece under at_lps_mm to `bone`
  Merge,         // `bone` into `into`
  Split,         // `bone` cut from at_lps_mm to to_lps_mm across `axis`; the rest → new_bone
  SetThreshold,  // `bone` grown again from its accepted seeds with lower_hu as its bone threshold
  Margin,        // `bone` grown into the background by margin_mm (> 0) or shrunk by it (< 0)
  Undo,
  Redo,
  SaveLabels,  // .seg.nrrd or .nii.gz at `path`
  SaveSeeds,   // .mrk.json at `path`, with every seed's state
  SaveLog,     // the session's log so far, as a studio script at `path`
  // The view's (the window's, or a headless one's), not the session's:
  SetCrosshair,  // the three slices through at_lps_mm
  SetWindow,     // window/level: `window` and `level` in HU, or a `preset` (bone, soft_tissue)
  SaveSlices,    // the three slice views as PNGs: `path`-axial.png, -coronal.png, -sagittal.png
  Screenshot,    // the window (four-up: slices and the 3D view) as a PNG at `path`
};

// What kind of action a row is; an action may be several.
enum StudioActionFlag : unsigned {
  kViewAction = 1u << 0,     // the view's: changes no seed or label and is not logged
  kSaveAction = 1u << 1,     // only writes a file: not logged
  kRunsLong = 1u << 2,       // the window runs it on its worker, with progress and Cancel
  kChangesLabels = 1u << 3,  // the labels may change (the 3D view's meshes are made again)
  kGivesABone = 1u << 4,     // it gives seeds or voxels to `bone` (a reopened session goes on with it)
};

// One row per action: how scripts spell it, the keys it needs and may have besides
// "do", and its flags. The session's handler of each is in core/studio.
struct StudioActionRow {
  StudioActionKind kind;
  const char* name;
  std::vector<std::string> required, optional;
  unsigned flags = 0;
  bool has(StudioActionFlag flag) const { return (flags & flag) != 0; }
};
const std::vector<StudioActionRow>& studioActionRows();
const StudioActionRow& studioActionRow(StudioActionKind kind);

inline bool isViewAction(StudioActionKind kind) { return studioActionRow(kind).has(kViewAction); }
inline bool isSaveAction(StudioActionKind kind) { return studioActionRow(kind).has(kSaveAction); }

struct StudioAction {
  StudioActionKind kind = StudioActionKind::FindSeeds;
  Vec3 at_lps_mm{0, 0, 0}, to_lps_mm{0, 0, 0};
  double radius_mm = 0;
  std::string bone, into, new_bone;
  std::filesystem::path path;
  double window = 0, level = 0;          // set_window, HU
  std::string preset;                    // set_window: "bone" or "soft_tissue" instead
  bool disc = false;                     // paint/erase: a disc in one slice instead of a sphere
  bool full = false;                     // segment: every bone, even when one bone's seeds changed
  std::vector<Vec3> path_lps_mm{};       // paint/erase: where the stroke went on to from at_lps_mm (a drag)
  int axis = 2;                          // the slice's axis, for a disc and a split
  int lower_hu = 0;                      // set_threshold: the bone\'s lower threshold, HU
  double margin_mm = 0;                  // margin: grow (> 0) or shrink (< 0) by this, mm
  labelling::BrushMaskUses brush_masks;  // paint: the masks on, by key (labelling/BrushMasks.h: "hu_range")
  std::optional<Rgb> colour;
};

// An action with the keys most take; the others are set on the result.
inline StudioAction makeAction(StudioActionKind kind, const Vec3& at_lps_mm = {0, 0, 0}, double radius_mm = 0,
                               std::string bone = {}) {
  StudioAction a;
  a.kind = kind;
  a.at_lps_mm = at_lps_mm;
  a.radius_mm = radius_mm;
  a.bone = std::move(bone);
  return a;
}

// The action's name as scripts spell it ("accept_near").
const char* actionName(StudioActionKind kind);

// Errors name the file, the step (from 1) and its action: "ui.json: step 3
// (accept_near): no 'bone'". An unknown action or key is refused.
Expected<std::vector<StudioAction>> parseStudioScript(const std::string& json_text, const std::string& file);
Expected<std::vector<StudioAction>> readStudioScript(const std::filesystem::path& path);

// Through a temporary file renamed into place.
Status writeStudioScript(const std::vector<StudioAction>& actions, const std::filesystem::path& path);
std::string formatStudioScript(const std::vector<StudioAction>& actions);

// Which CT a session was made on: where it was read from, its grid, and a
// checksum of its voxels, so a session is never reopened on another scan.
struct CtFingerprint {
  std::filesystem::path path;
  Index3 size{0, 0, 0};
  Vec3 spacing_mm{0, 0, 0}, origin_lps_mm{0, 0, 0};
  uint64_t checksum = 0;  // FNV-1a, 64 bits, over the int16 HU voxels in file order
};

// What the studio's views showed: the crosshair the three slices go through,
// the window/level (HU) and the labels' opacity over the CT.
struct StudioViewState {
  Vec3 crosshair_lps_mm{0, 0, 0};
  double window = 0, level = 0;
  double overlay_opacity = 0;
};

// A studio session file (.session.json): its CT and the log of every action, so
// reopening replays the session to exactly where the user left it, undo history
// included, and the view as it was last saved (optional: older files have none).
//
//   {"osteon_studio_session": 1,
//    "ct": {"path": "knee.nrrd", "size": [512, 512, 156], "spacing_mm": [...],
//           "origin_lps_mm": [...], "checksum": "9f3a…"},
//    "view": {"crosshair_lps_mm": [...], "window": 1000, "level": 400, "overlay_opacity": 0.4},
//    "steps": [...as a studio script's...]}
struct StudioSessionFile {
  CtFingerprint ct;
  std::vector<StudioAction> log;
  std::optional<StudioViewState> view;
};
Expected<StudioSessionFile> parseStudioSession(const std::string& json_text, const std::string& file);
Expected<StudioSessionFile> readStudioSession(const std::filesystem::path& path);
Status writeStudioSession(const StudioSessionFile& session, const std::filesystem::path& path);

}  // namespace osteon::formats
