#include "StudioInput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "EventPixels.h"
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

void StudioInput::saveAll() {
  const StudioFiles& files = controller_.files();
  StudioAction labels = formats::makeAction(StudioActionKind::SaveLabels);
  labels.path = files.labels;
  StudioAction seeds = formats::makeAction(StudioActionKind::SaveSeeds);
  seeds.path = files.seeds;
  std::string said;
  for (const StudioAction& save : {labels, seeds}) {
    if (save.kind == StudioActionKind::SaveLabels && controller_.session().labels().table.labels.empty()) continue;
    controller_.request(save);
    said += (said.empty() ? "" : "; ") + controller_.status();
  }
  if (!files.session.empty()) {
    Status s = controller_.session().saveSession(files.session);
    said += "; " + (s ? "session saved to " + files.session.string() : s.error().message);
  }
  controller_.say(said);
}

bool StudioInput::onKey(int key, bool ctrl, bool shift) {
  if (key == GUIEventAdapter::KEY_Escape) {
    if (controller_.busy()) {
      controller_.cancel();
      controller_.say("cancelling…");
    } else {
      quit_ = true;
    }
    return true;
  }
  if (ctrl) {
    switch (key) {
      case 'z':
        controller_.request(formats::makeAction(shift ? StudioActionKind::Redo : StudioActionKind::Undo));
        return true;
      case 'y':
        controller_.request(formats::makeAction(StudioActionKind::Redo));
        return true;
      case 's':
        if (controller_.busy()) {
          controller_.say("busy: saving waits until the work under way is done");
        } else {
          saveAll();
        }
        return true;
      default:
        return false;
    }
  }
  const VolumeGeometry& g = controller_.session().ct().smoothed.geometry;
  switch (key) {
    case 'f':
      controller_.request(formats::makeAction(StudioActionKind::FindSeeds));
      return true;
    case 'g':
      controller_.request(formats::makeAction(StudioActionKind::Segment));
      return true;
    case 'b':
    case 't': {
      StudioAction window = formats::makeAction(StudioActionKind::SetWindow);
      window.preset = key == 'b' ? "bone" : "soft_tissue";
      controller_.request(window);
      return true;
    }
    case 'h':
      toggleHelp();
      return true;
    case 's':
    case 'p':
    case 'e':
      controller_.setTool(key == 's' ? StudioTool::Seeds : key == 'p' ? StudioTool::Paint : StudioTool::Erase);
      controller_.say(key == 's'   ? "tool: seeds"
                      : key == 'p' ? "tool: paint " + controller_.currentBone()
                                   : "tool: erase");
      return true;
    case '[':
    case ']': {
      double& r = controller_.brush().radius_mm;
      r = std::clamp(key == ']' ? r * 1.25 : r / 1.25, 0.5, 50.0);
      char said[64];
      std::snprintf(said, sizeof said, "brush radius %.1f mm", r);
      controller_.say(said);
      return true;
    }
    case GUIEventAdapter::KEY_Page_Up:
    case GUIEventAdapter::KEY_Page_Down: {
      const auto axis = sliceAxisOf(press_hit_.pane);  // the view the mouse was last over
      if (!axis) return false;
      controller_.view().stepSlice(*axis, key == GUIEventAdapter::KEY_Page_Up ? 1 : -1, g);
      controller_.viewChanged();
      return true;
    }
    default:
      return false;
  }
}

void StudioInput::onClick(const PaneHit& hit, bool ctrl) {
  const auto axis = sliceAxisOf(hit.pane);
  if (!axis || !hit.on_image) return;
  const VolumeGeometry& g = controller_.session().ct().smoothed.geometry;
  const Vec3 lps = controller_.view().lpsAt(*axis, hit.u, hit.v, g);
  if (ctrl) {
    controller_.request(at(StudioActionKind::AddSeed, lps, 0, controller_.currentBone()));
    return;
  }
  if (!controller_.busy()) {
    // The seed nearest the click among those drawn on this slice.
    const double in_plane = kSeedPickVoxels * std::max(g.spacing_mm[0], g.spacing_mm[1]);
    const int a = osgkit::acrossAxis(*axis);
    const double off_plane = g.spacing_mm[a] / 2;
    const segmentation::SeedSession& seeds = controller_.session().seeds();
    std::optional<segmentation::SessionSeed> nearest;
    double best = 1e300;
    for (size_t id : seeds.near(lps, std::hypot(in_plane, off_plane))) {
      const segmentation::SessionSeed seed = *seeds.seed(id);
      const Vec3& p = seed.seed.lps_mm;
      if (std::abs(p[a] - lps[a]) > off_plane) continue;
      const double d = std::hypot(p[0] - lps[0], p[1] - lps[1], p[2] - lps[2]);
      if (d < best) best = d, nearest = seed;
    }
    if (nearest) {
      const Vec3& p = nearest->seed.lps_mm;
      constexpr double kJustThisSeedMm = 1e-3;
      switch (nearest->state) {
        case SeedState::Candidate:
          controller_.request(at(StudioActionKind::AcceptNear, p, kJustThisSeedMm, controller_.currentBone()));
          return;
        case SeedState::Accepted:
          controller_.request(at(StudioActionKind::DiscardNear, p, kJustThisSeedMm));
          return;
        case SeedState::Discarded:
          controller_.request(at(StudioActionKind::AddSeed, p, 0, controller_.currentBone()));
          return;
      }
    }
  }
  controller_.view().setCrosshair(lps);
  controller_.viewChanged();
}

bool StudioInput::brushing() const {
  return controller_.tool() != StudioTool::Seeds && button_ == GUIEventAdapter::LEFT_MOUSE_BUTTON;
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

bool StudioInput::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter& /*actions*/) {
  const bool ctrl = (event.getModKeyMask() & GUIEventAdapter::MODKEY_CTRL) != 0;
  const bool shift = (event.getModKeyMask() & GUIEventAdapter::MODKEY_SHIFT) != 0;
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
    case GUIEventAdapter::SCROLL: {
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
    case GUIEventAdapter::PUSH: {
      if (panels_.wantsMouse()) return false;
      const auto [x, y] = windowPixelOf(event);
      const auto hit = scene_.hit(x, y);
      if (!hit) return false;
      pressed_ = true;
      dragged_ = false;
      button_ = event.getButton();
      press_x_ = last_x_ = x;
      press_y_ = last_y_ = y;
      press_hit_ = *hit;
      stroke_.clear();
      if (brushing()) strokeTo(*hit);
      return true;
    }
    case GUIEventAdapter::DRAG: {
      if (!pressed_) return false;
      const auto [x, y] = windowPixelOf(event);
      if (std::hypot(x - press_x_, y - press_y_) > kClickSlopPx) dragged_ = true;
      if (brushing() && !shift) {
        if (const auto hit = scene_.hit(x, y); hit && hit->pane == press_hit_.pane) strokeTo(*hit);
      } else if (dragged_) {
        onDrag(press_hit_, x - last_x_, y - last_y_, button_, shift);
      }
      last_x_ = x;
      last_y_ = y;
      return true;
    }
    case GUIEventAdapter::RELEASE: {
      if (!pressed_) return false;
      pressed_ = false;
      if (brushing() && !shift)
        endStroke();
      else if (!dragged_ && button_ == GUIEventAdapter::LEFT_MOUSE_BUTTON)
        onClick(press_hit_, ctrl);
      const auto [x, y] = windowPixelOf(event);
      hover(x, y);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace osteon::studio_app
