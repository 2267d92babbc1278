#include "StudioInput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "EventPixels.h"
#include "SeedPointing.h"
#include "common/Text.h"

namespace osteon::studio_app {
namespace {

using formats::StudioAction;
using formats::StudioActionKind;
using osgGA::GUIEventAdapter;

constexpr double kClickSlopPx = 4;     // a release this near the press is a click
constexpr double kSeedPickVoxels = 4;  // a click this near a seed's marker, in-plane voxels, picks it
constexpr double kWindowHuPerPx = 4;   // Shift+drag across
constexpr double kLevelHuPerPx = 2;    // Shift+drag up and down
constexpr double kOrbitRadPerPx = 0.01;

StudioAction at(StudioActionKind kind, const Vec3& lps_mm, double radius_mm = 0, std::string bone = {}) {
  return formats::makeAction(kind, lps_mm, radius_mm, std::move(bone));
}

// The box between two points of a slice, one voxel thick across it (`across`:
// the slice's index axis), corners as the box actions take them.
std::pair<Vec3, Vec3> sliceBox(const Vec3& a, const Vec3& b, int across, const VolumeGeometry& g) {
  Vec3 lo = a, hi = b;
  for (int axis = 0; axis < 3; ++axis)
    if (lo[axis] > hi[axis]) std::swap(lo[axis], hi[axis]);
  lo[across] -= g.spacing_mm[across] / 2;
  hi[across] += g.spacing_mm[across] / 2;
  return {lo, hi};
}

// `stem` with the first number that makes it no bone's name yet: "tibia part 2".
std::string freeBoneName(const LabelTable& table, const std::string& stem) {
  for (int n = 2;; ++n) {
    const std::string name = stem + " " + std::to_string(n);
    if (!table.findByName(name)) return name;
  }
}

}  // namespace

std::string describePoint(const CtVolume& ct, const Vec3& lps_mm) {
  const Index3 v = nearestVoxel(ct.geometry, lps_mm);
  if (!ct.geometry.contains(v)) return "";
  char text[160];
  std::snprintf(text, sizeof text, "HU %s at LPS (%.1f, %.1f, %.1f) mm, RAS (%.1f, %.1f, %.1f)",
                withThousands(ct.at(v[0], v[1], v[2])).c_str(), lps_mm[0], lps_mm[1], lps_mm[2], -lps_mm[0], -lps_mm[1],
                lps_mm[2]);
  return text;
}

StudioInput::StudioInput(StudioController& controller, StudioScene& scene, const ImGuiLayer& panels)
    : controller_(controller), scene_(scene), panels_(panels) {}

// The studio's mouse and keys, one row per line of the help panel (StudioPanels
// shows them): onKey dispatches through the same rows, so a binding is declared
// once. Rows without chords are the mouse's (handle()) or a section's title.
const std::vector<StudioInput::HelpRow>& StudioInput::helpRows() {
  using I = StudioInput;
  using K = GUIEventAdapter;
  static const std::vector<HelpRow> rows = {
      {"Slice views", "", {}},
      {"wheel, PgUp / PgDn",
       "next / previous slice",
       {{K::KEY_Page_Up, false, &I::sliceKey}, {K::KEY_Page_Down, false, &I::sliceKey}}},
      {"click", "crosshair there; on a seed: validate it", {}},
      {"", "candidate -> accepted -> discarded", {}},
      {"double click a seed", "accept it and the candidates connected to it", {}},
      {"drag from a seed", "move it", {}},
      {"drag / Ctrl+drag", "a box: accept its candidates / discard its seeds", {}},
      {"Alt+drag", "a box: its candidates and accepted seeds to the current bone", {}},
      {"Ctrl+click", "a new seed, in the current bone", {}},
      {"Shift+drag", "window (across), level (up and down)", {}},
      {"right drag, Ctrl+wheel", "zoom", {}},
      {"middle drag", "pan", {}},
      {"drag (paint, erase)", "a brush stroke of the current bone", {}},
      {"click (piece)", "the connected piece to the current bone", {}},
      {"drag (cut)", "cut the bone under the line in two", {}},
      {"3D view", "", {}},
      {"drag", "turn", {}},
      {"Keys", "", {}},
      {"F / G",
       "find seeds / segment (Shift+G: every bone)",
       {{'f', false, &I::findSeedsKey}, {'g', false, &I::segmentKey}}},
      {"K", "confidence: the doubtful voxels hatched, the bones listed", {{'k', false, &I::confidenceKey}}},
      {"M", "build the models and handle them (Esc: back)", {{'m', false, &I::buildModelsKey}}},
      {"V", "seeds in stereo: the planes in 3D, the stylus (Esc: back)", {{'v', false, &I::stereoSeedsKey}}},
      {"A / D",
       "accept the slice's candidates / discard its seeds",
       {{'a', false, &I::wholeSliceKey}, {'d', false, &I::wholeSliceKey}}},
      {"Delete",
       "delete the seed under the mouse",
       {{K::KEY_Delete, false, &I::deleteSeedKey}, {K::KEY_BackSpace, false, &I::deleteSeedKey}}},
      {"B / T", "bone / soft-tissue window", {{'b', false, &I::windowPresetKey}, {'t', false, &I::windowPresetKey}}},
      {"L", "the view under the mouse alone, or all four", {{'l', false, &I::oneBigKey}}},
      {"O", "the slice planes in the 3D view: hide, or show again", {{'o', false, &I::planesKey}}},
      {"Ctrl+Z / Ctrl+Y", "undo / redo (seeds and labels)", {{'z', true, &I::undoKey}, {'y', true, &I::redoKey}}},
      {"Ctrl+S", "save labels, seeds and session", {{'s', true, &I::saveKey}}},
      {"S / P / E / I / C",
       "seed / paint / erase / piece / cut tool",
       {{'s', false, &I::toolKey},
        {'p', false, &I::toolKey},
        {'e', false, &I::toolKey},
        {'i', false, &I::toolKey},
        {'c', false, &I::toolKey}}},
      {"[ / ]", "smaller / larger brush", {{'[', false, &I::brushKey}, {']', false, &I::brushKey}}},
      {"H", "this help", {{'h', false, &I::helpKey}}},
      {"Esc", "cancel the work under way, or quit", {{K::KEY_Escape, false, &I::escapeKey}}},
  };
  return rows;
}

bool StudioInput::onKey(int key, bool ctrl, bool shift) {
  if (key == GUIEventAdapter::KEY_Escape)
    ctrl = false;  // Esc cancels or quits whatever is held
  else
    quit_asked_ = false;  // asked again at the next Esc
  for (const HelpRow& row : helpRows())
    for (const KeyChord& chord : row.chords)
      if (chord.key == key && chord.ctrl == ctrl) return (this->*chord.run)(key, shift);
  return false;
}

bool StudioInput::escapeKey(int, bool) {
  if (controller_.busy()) {
    controller_.cancel();
    controller_.say("cancelling…");
  } else if (controller_.labelsUnsaved() && !quit_asked_) {
    quit_asked_ = true;
    controller_.say("the labels have changes not saved: Ctrl+S saves them; Esc again quits without them");
  } else {
    quit_ = true;
  }
  return true;
}

bool StudioInput::undoKey(int, bool shift) {
  controller_.request(formats::makeAction(shift ? StudioActionKind::Redo : StudioActionKind::Undo));
  return true;
}

bool StudioInput::redoKey(int, bool) {
  controller_.request(formats::makeAction(StudioActionKind::Redo));
  return true;
}

bool StudioInput::saveKey(int, bool) {
  if (controller_.busy())
    controller_.say("busy: saving waits until the work under way is done");
  else
    controller_.saveAll();
  return true;
}

bool StudioInput::findSeedsKey(int, bool) {
  controller_.request(formats::makeAction(StudioActionKind::FindSeeds));
  return true;
}

bool StudioInput::segmentKey(int, bool shift) {  // Shift: every bone again, even when one bone's seeds changed
  StudioAction segment = formats::makeAction(StudioActionKind::Segment);
  segment.full = shift;
  controller_.request(segment);
  return true;
}

bool StudioInput::confidenceKey(int, bool) {
  controller_.request(formats::makeAction(StudioActionKind::Confidence));
  return true;
}

bool StudioInput::windowPresetKey(int key, bool) {
  StudioAction window = formats::makeAction(StudioActionKind::SetWindow);
  window.preset = key == 'b' ? "bone" : "soft_tissue";
  controller_.request(window);
  return true;
}

bool StudioInput::helpKey(int, bool) {
  toggleHelp();
  return true;
}

bool StudioInput::toolKey(int key, bool) {
  static const std::map<int, std::pair<StudioTool, const char*>> tools = {
      {'s', {StudioTool::Seeds, "seeds: a click validates, a drag from a seed moves it, elsewhere boxes seeds"}},
      {'p', {StudioTool::Paint, "paint "}},
      {'e', {StudioTool::Erase, "erase"}},
      {'i', {StudioTool::Piece, "piece: a click gives the connected piece under it to "}},
      {'c', {StudioTool::Cut, "cut: drag a line across a bone to cut it in two"}}};
  const auto& [tool, said] = tools.at(key);
  controller_.setTool(tool);
  const bool names_bone = tool == StudioTool::Paint || tool == StudioTool::Piece;
  controller_.say(std::string("tool: ") + said + (names_bone ? controller_.currentBone() : ""));
  return true;
}

bool StudioInput::wholeSliceKey(int key, bool) {
  wholeSlice(key == 'a');
  return true;
}

bool StudioInput::buildModelsKey(int, bool) {
  requestBuildModels();
  return true;
}

bool StudioInput::stereoSeedsKey(int, bool) {
  requestStereoSeeds();
  return true;
}

bool StudioInput::oneBigKey(int, bool) {
  toggleOneBig();
  return true;
}

bool StudioInput::planesKey(int, bool) {
  scene_.setPlanesVisible(!scene_.planesVisible());
  controller_.say(scene_.planesVisible() ? "the slice planes shown in the 3D view"
                                         : "the slice planes hidden in the 3D view (O shows them)");
  return true;
}

bool StudioInput::deleteSeedKey(int, bool) {
  if (const auto seed = seedUnder(press_hit_))
    controller_.request(at(StudioActionKind::DeleteNear, seed->seed.lps_mm, kJustThisSeedMm));
  return true;
}

bool StudioInput::brushKey(int key, bool) {
  double& r = controller_.brush().radius_mm;
  r = std::clamp(key == ']' ? r * 1.25 : r / 1.25, 0.5, 50.0);
  char said[64];
  std::snprintf(said, sizeof said, "brush radius %.1f mm", r);
  controller_.say(said);
  return true;
}

bool StudioInput::sliceKey(int key, bool) {
  const auto axis = sliceAxisOf(press_hit_.pane);  // the view the mouse was last over
  if (!axis) return false;
  controller_.view().stepSlice(*axis, key == GUIEventAdapter::KEY_Page_Up ? 1 : -1,
                               controller_.session().ct().smoothed.geometry);
  controller_.viewChanged();
  return true;
}

std::optional<Vec3> StudioInput::lpsOf(const PaneHit& hit) const {
  const auto axis = sliceAxisOf(hit.pane);
  if (!axis || !hit.on_image) return std::nullopt;
  return controller_.view().lpsAt(*axis, hit.u, hit.v, controller_.session().ct().smoothed.geometry);
}

std::optional<segmentation::SessionSeed> StudioInput::seedUnder(const PaneHit& hit) const {
  const auto lps = lpsOf(hit);
  if (!lps) return std::nullopt;
  // The seed nearest the point among those drawn on this slice.
  const VolumeGeometry& g = controller_.session().ct().smoothed.geometry;
  const double in_plane = kSeedPickVoxels * std::max(g.spacing_mm[0], g.spacing_mm[1]);
  const int a = osgkit::acrossAxis(*sliceAxisOf(hit.pane));
  const double off_plane = g.spacing_mm[a] / 2;
  const segmentation::SeedSession& seeds = controller_.session().seeds();
  std::optional<segmentation::SessionSeed> nearest;
  double best = 1e300;
  for (size_t id : seeds.near(*lps, std::hypot(in_plane, off_plane))) {
    const segmentation::SessionSeed seed = *seeds.seed(id);
    const Vec3& p = seed.seed.lps_mm;
    if (std::abs(p[a] - (*lps)[a]) > off_plane) continue;
    const double d = norm(p - *lps);
    if (d < best) best = d, nearest = seed;
  }
  return nearest;
}

void StudioInput::onClick(const PaneHit& hit, bool ctrl) {
  const auto lps = lpsOf(hit);
  if (!lps) return;
  if (ctrl) {
    controller_.request(at(StudioActionKind::AddSeed, *lps, 0, controller_.currentBone()));
    return;
  }
  if (controller_.tool() == StudioTool::Piece) {
    controller_.request(at(StudioActionKind::AssignPiece, *lps, 0, controller_.currentBone()));
    return;
  }
  if (controller_.tool() == StudioTool::Seeds && !controller_.busy())
    if (const auto seed = seedUnder(hit)) {
      controller_.request(toggleSeedAction(*seed, controller_.currentBone()));
      return;
    }
  controller_.view().setCrosshair(*lps);
  controller_.viewChanged();
}

void StudioInput::onDoubleClick(const PaneHit& hit) {
  if (controller_.tool() != StudioTool::Seeds || controller_.busy()) return;
  if (const auto seed = seedUnder(hit))
    controller_.request(
        at(StudioActionKind::AcceptGroup, seed->seed.lps_mm, kJustThisSeedMm, controller_.currentBone()));
}

void StudioInput::dragGuide(const PaneHit& to) {
  const PaneHit& from = press_hit_;
  if (to.pane != from.pane || !sliceAxisOf(from.pane)) return;
  if (controller_.tool() == StudioTool::Seeds)
    scene_.showGuide(from.pane, from.u, from.v, to.u, to.v, press_seed_ ? GuideShape::Line : GuideShape::Box);
  else if (controller_.tool() == StudioTool::Cut)
    scene_.showGuide(from.pane, from.u, from.v, to.u, to.v, GuideShape::Line);
}

void StudioInput::endToolDrag(const PaneHit& to, bool ctrl, bool alt) {
  const auto from_lps = lpsOf(press_hit_), to_lps = to.pane == press_hit_.pane ? lpsOf(to) : std::nullopt;
  if (!from_lps || !to_lps) return;
  const int across = osgkit::acrossAxis(*sliceAxisOf(press_hit_.pane));
  if (controller_.tool() == StudioTool::Seeds) {
    if (press_seed_) {
      StudioAction move = at(StudioActionKind::MoveSeed, *press_seed_, kJustThisSeedMm);
      move.to_lps_mm = *to_lps;
      controller_.request(move);
      return;
    }
    const auto [lo, hi] = sliceBox(*from_lps, *to_lps, across, controller_.session().ct().smoothed.geometry);
    StudioAction box = ctrl  ? at(StudioActionKind::DiscardInBox, lo)
                       : alt ? at(StudioActionKind::AssignInBox, lo, 0, controller_.currentBone())
                             : at(StudioActionKind::AcceptInBox, lo, 0, controller_.currentBone());
    box.to_lps_mm = hi;
    controller_.request(box);
  } else if (controller_.tool() == StudioTool::Cut) {
    // The bone under the line's middle is the one cut; the current one when none is.
    const LabelledVolume& labels = controller_.session().labels();
    const Index3 middle = nearestVoxel(labels.image.geometry, 0.5 * (*from_lps + *to_lps));
    const LabelInfo* under = labels.image.geometry.contains(middle)
                                 ? labels.table.findByValue(labels.image.at(middle[0], middle[1], middle[2]))
                                 : nullptr;
    StudioAction cut = at(StudioActionKind::Split, *from_lps, 0, under ? under->name : controller_.currentBone());
    cut.to_lps_mm = *to_lps;
    cut.axis = across;
    cut.new_bone = freeBoneName(labels.table, cut.bone + " part");
    controller_.request(cut);
  }
}

void StudioInput::toggleOneBig() {
  scene_.showOneBig(scene_.bigPane() ? std::nullopt : std::optional<StudioPane>(press_hit_.pane));
  controller_.say(scene_.bigPane() ? "one view: L again shows all four" : "four views");
}

void StudioInput::requestStereoSeeds() {
  if (controller_.busy())
    controller_.say("busy: the stereo view waits until the work under way is done");
  else
    stereo_seeds_ = true;
}

void StudioInput::wholeSlice(bool accept) {
  const auto axis = sliceAxisOf(press_hit_.pane);  // the view the mouse was last over
  if (!axis) return;
  const VolumeGeometry& g = controller_.session().ct().smoothed.geometry;
  const StudioView& view = controller_.view();
  const auto [lo, hi] = sliceBox(view.lpsAt(*axis, 0, 0, g), view.lpsAt(*axis, 1, 1, g), osgkit::acrossAxis(*axis), g);
  StudioAction box = accept ? at(StudioActionKind::AcceptInBox, lo, 0, controller_.currentBone())
                            : at(StudioActionKind::DiscardInBox, lo);
  box.to_lps_mm = hi;
  controller_.request(box);
}

bool StudioInput::brushing() const {
  const StudioTool tool = controller_.tool();
  return (tool == StudioTool::Paint || tool == StudioTool::Erase) && button_ == GUIEventAdapter::LEFT_MOUSE_BUTTON;
}

bool StudioInput::toolDrags(bool shift) const {
  const StudioTool tool = controller_.tool();
  return (tool == StudioTool::Seeds || tool == StudioTool::Cut) && button_ == GUIEventAdapter::LEFT_MOUSE_BUTTON &&
         !shift && sliceAxisOf(press_hit_.pane).has_value();
}

void StudioInput::strokeTo(const PaneHit& hit) {
  const auto axis = sliceAxisOf(hit.pane);
  if (!axis || !hit.on_image) return;
  const Vec3 p = controller_.view().lpsAt(*axis, hit.u, hit.v, controller_.session().ct().smoothed.geometry);
  if (!stroke_.empty()) {
    const Vec3 d = p - stroke_.back();
    if (std::sqrt(dot(d, d)) < controller_.brush().radius_mm / 4) return;
  }
  stroke_.push_back(p);
}

void StudioInput::endStroke() {
  if (stroke_.empty()) return;
  const auto axis = sliceAxisOf(press_hit_.pane);
  StudioAction a =
      at(controller_.tool() == StudioTool::Paint ? StudioActionKind::Paint : StudioActionKind::Erase, stroke_.front(),
         controller_.brush().radius_mm, controller_.tool() == StudioTool::Paint ? controller_.currentBone() : "");
  a.path_lps_mm.assign(stroke_.begin() + 1, stroke_.end());
  a.disc = !controller_.brush().sphere;
  if (a.kind == StudioActionKind::Paint) a.brush_masks = controller_.brush().masksOn();
  a.axis = osgkit::acrossAxis(*axis);
  stroke_.clear();
  controller_.request(a);
}

void StudioInput::onDrag(const PaneHit& at_press, double dx, double dy, int button, bool shift) {
  const PixelRect& r = scene_.paneRect(at_press.pane);
  if (at_press.pane == StudioPane::ThreeD) {
    scene_.orbit(-dx * kOrbitRadPerPx, -dy * kOrbitRadPerPx);
    return;
  }
  if (button == GUIEventAdapter::LEFT_MOUSE_BUTTON && shift) {
    osgkit::WindowLevel w = controller_.view().window();
    w.window = std::max(1.0, w.window + dx * kWindowHuPerPx);
    w.level += dy * kLevelHuPerPx;
    controller_.view().setWindow(w);
    controller_.viewChanged();
  } else if (button == GUIEventAdapter::RIGHT_MOUSE_BUTTON) {
    scene_.zoom(at_press.pane, std::exp(dy * 0.01), at_press.u, at_press.v);
  } else if (button == GUIEventAdapter::MIDDLE_MOUSE_BUTTON) {
    scene_.pan(at_press.pane, dx / std::max(1, r.width), -dy / std::max(1, r.height));
  }
}

void StudioInput::hover(double x, double y) {
  const auto hit = scene_.hit(x, y);
  cursor_text_.clear();
  if (!hit) return;
  if (!pressed_) press_hit_ = *hit;  // PgUp/PgDn act on the view under the mouse
  const auto axis = sliceAxisOf(hit->pane);
  if (!axis || !hit->on_image) return;
  const CtVolume& ct = controller_.session().ct().smoothed;
  cursor_text_ = describePoint(ct, controller_.view().lpsAt(*axis, hit->u, hit->v, ct.geometry));
}

// The wheel: the slice under the mouse steps (Ctrl: the view zooms about the cursor).
bool StudioInput::onScroll(const GUIEventAdapter& event, bool ctrl) {
  if (panels_.wantsMouse()) return false;
  const auto [x, y] = windowPixelOf(event);
  const auto hit = scene_.hit(x, y);
  if (!hit) return false;
  const auto axis = sliceAxisOf(hit->pane);
  if (!axis) return false;
  const int step = event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP ? 1 : -1;
  if (ctrl) {
    scene_.zoom(hit->pane, step > 0 ? 1.25 : 0.8, hit->u, hit->v);
  } else {
    controller_.view().stepSlice(*axis, step, controller_.session().ct().smoothed.geometry);
    controller_.viewChanged();
  }
  hover(x, y);
  return true;
}

// A button pressed on a view: where, and what a drag from there would do.
bool StudioInput::onPress(const GUIEventAdapter& event, bool shift) {
  if (panels_.wantsMouse()) return false;
  const auto [x, y] = windowPixelOf(event);
  const auto hit = scene_.hit(x, y);
  if (!hit) return false;
  // OSG's X11 window sends two presses for a double click, not a DOUBLECLICK: a second
  // left press soon after a click, where it was, is one.
  if (event.getButton() == GUIEventAdapter::LEFT_MOUSE_BUTTON && last_click_ &&
      event.getTime() - last_click_->time_s <= kDoubleClickSeconds &&
      std::hypot(x - last_click_->x, y - last_click_->y) <= kClickSlopPx) {
    last_click_.reset();
    onDoubleClick(*hit);
    return true;  // its release is no click
  }
  pressed_ = true;
  dragged_ = false;
  button_ = event.getButton();
  press_x_ = last_x_ = x;
  press_y_ = last_y_ = y;
  press_hit_ = *hit;
  press_seed_.reset();
  if (toolDrags(shift) && controller_.tool() == StudioTool::Seeds)
    if (const auto seed = seedUnder(*hit)) press_seed_ = seed->seed.lps_mm;
  stroke_.clear();
  if (brushing()) strokeTo(*hit);
  return true;
}

// The mouse moved with a button held: a brush stroke, a tool's guide, or the view turned or panned.
bool StudioInput::onDragEvent(const GUIEventAdapter& event, bool shift) {
  if (!pressed_) return false;
  const auto [x, y] = windowPixelOf(event);
  if (std::hypot(x - press_x_, y - press_y_) > kClickSlopPx) dragged_ = true;
  if (brushing() && !shift) {
    if (const auto hit = scene_.hit(x, y); hit && hit->pane == press_hit_.pane) strokeTo(*hit);
  } else if (dragged_ && toolDrags(shift)) {
    if (const auto hit = scene_.hit(x, y)) dragGuide(*hit);
  } else if (dragged_) {
    onDrag(press_hit_, x - last_x_, y - last_y_, button_, shift);
  }
  last_x_ = x;
  last_y_ = y;
  return true;
}

// The button let go: the stroke or the tool's drag done, or a click.
bool StudioInput::onRelease(const GUIEventAdapter& event, bool ctrl, bool shift, bool alt) {
  if (!pressed_) return false;
  pressed_ = false;
  const auto [x, y] = windowPixelOf(event);
  if (brushing() && !shift) {
    endStroke();
  } else if (dragged_ && toolDrags(shift)) {
    if (const auto hit = scene_.hit(x, y)) endToolDrag(*hit, ctrl, alt);
    scene_.hideGuide();
  } else if (!dragged_ && button_ == GUIEventAdapter::LEFT_MOUSE_BUTTON) {
    onClick(press_hit_, ctrl);
    last_click_ = PastClick{event.getTime(), press_x_, press_y_};
  }
  hover(x, y);
  return true;
}

bool StudioInput::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter& /*actions*/) {
  const bool ctrl = (event.getModKeyMask() & GUIEventAdapter::MODKEY_CTRL) != 0;
  const bool shift = (event.getModKeyMask() & GUIEventAdapter::MODKEY_SHIFT) != 0;
  const bool alt = (event.getModKeyMask() & GUIEventAdapter::MODKEY_ALT) != 0;
  switch (event.getEventType()) {
    case GUIEventAdapter::KEYDOWN:
      if (panels_.wantsKeyboard()) return false;
      return onKey(event.getUnmodifiedKey(), ctrl, shift);
    case GUIEventAdapter::CLOSE_WINDOW:
    case GUIEventAdapter::QUIT_APPLICATION:
      quit_ = true;
      return true;
    case GUIEventAdapter::MOVE: {
      const auto [x, y] = windowPixelOf(event);
      hover(x, y);
      return false;
    }
    case GUIEventAdapter::SCROLL:
      return onScroll(event, ctrl);
    case GUIEventAdapter::PUSH:
      return onPress(event, shift);
    case GUIEventAdapter::DOUBLECLICK: {
      if (panels_.wantsMouse() || event.getButton() != GUIEventAdapter::LEFT_MOUSE_BUTTON) return false;
      const auto [x, y] = windowPixelOf(event);
      if (const auto hit = scene_.hit(x, y)) onDoubleClick(*hit);
      return true;
    }
    case GUIEventAdapter::DRAG:
      return onDragEvent(event, shift);
    case GUIEventAdapter::RELEASE:
      return onRelease(event, ctrl, shift, alt);
    default:
      return false;
  }
}

}  // namespace osteon::studio_app
