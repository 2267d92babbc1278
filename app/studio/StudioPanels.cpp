#include "StudioPanels.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include <imgui.h>

#include "common/Text.h"

namespace osteon::studio_app {
namespace {

using formats::StudioActionKind;

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

bool plainButton(const char* label, const char* tip, bool enabled) {
  if (!enabled) ImGui::BeginDisabled();
  const bool pressed = ImGui::Button(label);
  if (!enabled) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
  return pressed && enabled;
}

ImVec4 colourOf(const Rgb& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), 1};
}

}  // namespace

bool StudioPanels::button(const char* label, const char* tip, bool enabled) {
  const bool pressed = plainButton(label, tip, enabled);
  remember(label);
  return pressed;
}

void StudioPanels::remember(const std::string& id) {
  const ImVec2 from = ImGui::GetItemRectMin(), to = ImGui::GetItemRectMax();
  drawn_at_[id] = {from.x, from.y, to.x, to.y};
}

std::optional<WidgetRect> StudioPanels::drawnAt(const std::string& id) const {
  const auto found = drawn_at_.find(id);
  if (found == drawn_at_.end()) return std::nullopt;
  return found->second;
}

void StudioPanels::build() {
  workflow();
  statusLine();
  if (input_.helpShown()) help();
}

void StudioPanels::workflow() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - kPanelWidthPx, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidthPx, display.y - kStatusHeightPx));
  ImGui::Begin("Osteon studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  seedsAndBones();
  ImGui::Separator();
  progressOrSegment();
  ImGui::Separator();
  correct();
  ImGui::Separator();
  buildAndHandle();
  ImGui::Separator();
  viewSettings();
  ImGui::Separator();
  history();
  ImGui::Separator();
  saving();
  if (button("Help (H)", "the keys and the mouse")) input_.toggleHelp();
  ImGui::End();
}

void StudioPanels::seedsAndBones() {
  const bool busy = controller_.busy();
  ImGui::TextUnformatted("1. Seeds");
  if (button("Find seeds (F)", "the automatic search: candidate seeds in every slice's cortical bone", !busy))
    controller_.request(formats::makeAction(StudioActionKind::FindSeeds));
  if (busy) {
    ImGui::TextDisabled("(the session is busy)");
    return;
  }
  const segmentation::SeedSession& seeds = controller_.session().seeds();
  int candidates = 0, accepted = 0, discarded = 0;
  std::map<std::string, int> per_bone;
  for (size_t id : seeds.ids()) {
    const segmentation::SessionSeed seed = *seeds.seed(id);
    if (seed.state == SeedState::Candidate) ++candidates;
    if (seed.state == SeedState::Discarded) ++discarded;
    if (seed.state == SeedState::Accepted) ++accepted, ++per_bone[seed.bone];
  }
  ImGui::Text("%s candidates, %s accepted, %s discarded", withThousands(candidates).c_str(),
              withThousands(accepted).c_str(), withThousands(discarded).c_str());
  if (button("Accept slice (A)", "the candidates of the slice the mouse was last over, into the current bone"))
    input_.wholeSlice(true);
  ImGui::SameLine();
  if (button("Discard slice (D)", "every seed of the slice the mouse was last over")) input_.wholeSlice(false);
  if (button("Seeds in stereo (V)",
             "the slice planes standing in 3D on the display (--stereo, --tracker, --display): the stylus's big "
             "button places a seed at its tip on a plane, the small one changes the state of the seed at its tip; "
             "Esc comes back here"))
    input_.requestStereoSeeds();

  ImGui::TextUnformatted("2. Bones");
  ImGui::TextWrapped("Click a candidate seed to accept it into the current bone (selected below).");
  const LabelTable& table = controller_.session().labels().table;
  const auto& summary = controller_.session().lastSegmentation();
  if (ImGui::BeginTable("bones", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("bone");
    ImGui::TableSetupColumn("seeds");
    ImGui::TableSetupColumn("mL");
    ImGui::TableHeadersRow();
    size_t index = 0;
    for (const std::string& name : controller_.boneNames()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const LabelInfo* label = table.findByName(name);
      ImGui::PushStyleColor(ImGuiCol_Text, colourOf(label ? label->color : defaultLabelColor(index)));
      if (ImGui::Selectable(name.c_str(), name == controller_.currentBone(), ImGuiSelectableFlags_SpanAllColumns))
        controller_.setCurrentBone(name);
      ImGui::PopStyleColor();
      tooltip("make this the bone that clicked and added seeds go to");
      ImGui::TableNextColumn();
      ImGui::Text("%d", per_bone.count(name) ? per_bone[name] : 0);
      ImGui::TableNextColumn();
      const segmentation::BoneSummary* bone = nullptr;
      if (summary)
        for (const auto& b : summary->bones)
          if (b.name == name) bone = &b;
      if (bone) ImGui::Text("%.1f", bone->volume_ml);
      ++index;
    }
    ImGui::EndTable();
  }
  ImGui::SetNextItemWidth(160);
  const bool entered = ImGui::InputTextWithHint("##newbone", "femur, tibia…", new_bone_, sizeof new_bone_,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  remember("##newbone");
  ImGui::SameLine();
  if ((button("New bone", "a bone of this name becomes the current one") || entered) && new_bone_[0]) {
    controller_.setCurrentBone(trim(new_bone_));
    controller_.say("new seeds go to " + controller_.currentBone());
    new_bone_[0] = 0;
  }
}

void StudioPanels::progressOrSegment() {
  ImGui::TextUnformatted("3. Segment");
  if (controller_.busy()) {
    const WorkProgress p = controller_.progress();
    char overlay[128];
    std::snprintf(overlay, sizeof overlay, "%s: %s %.0f %%", p.action.c_str(), p.stage.c_str(), 100 * p.fraction);
    ImGui::ProgressBar(static_cast<float>(p.fraction), ImVec2(-1, 0), overlay);
    ImGui::Text("%.1f s", p.seconds);
    ImGui::SameLine();
    if (button("Cancel (Esc)", "stop it; the session stays as it was before")) controller_.cancel();
    return;
  }
  if (button("Segment (G)",
             "grow, fill and label every bone from its accepted seeds; when one bone's seeds changed since the last "
             "segmentation, that bone alone among the others as they are"))
    controller_.request(formats::makeAction(StudioActionKind::Segment));
  ImGui::SameLine();
  if (button("All bones (Shift+G)", "the whole pipeline, every bone, whatever changed")) {
    formats::StudioAction segment = formats::makeAction(StudioActionKind::Segment);
    segment.full = true;
    controller_.request(segment);
  }
  warnings();
  confidence();
}

// Every warning and flag of the last segmentation, whole and wrapped to the panel; a
// click on one that names a bone makes it the current bone and centres the slices on it.
void StudioPanels::warnings() {
  const auto& result = controller_.session().lastSegmentation();
  if (!result) return;
  const std::vector<SegmentationNotice> notices = segmentationNotices(*result);
  if (notices.empty()) return;
  ImGui::Text("%zu warning%s: a click goes to the bone", notices.size(), notices.size() == 1 ? "" : "s");
  for (size_t n = 0; n < notices.size(); ++n) {
    const SegmentationNotice& notice = notices[n];
    ImGui::PushID(static_cast<int>(n));
    const ImVec2 start = ImGui::GetCursorScreenPos();
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored({1, 0.6f, 0.2f, 1}, "%s", notice.text.c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 end = ImGui::GetItemRectMax();
    // The whole wrapped text is the click's target.
    ImGui::SetCursorScreenPos(start);
    if (ImGui::InvisibleButton("go", ImVec2(std::max(1.0f, end.x - start.x), std::max(1.0f, end.y - start.y))) &&
        notice.centre_lps_mm) {
      controller_.setCurrentBone(notice.bone);
      controller_.view().setCrosshair(*notice.centre_lps_mm);
      controller_.viewChanged();
      controller_.say("at " + notice.bone + ": " + notice.text);
    }
    remember("warning " + std::to_string(n));
    tooltip(notice.text.c_str());
    ImGui::PopID();
  }
}

// The confidence button, then the bones from the least sure, while the labels
// are as it saw them; the slices hatch the doubtful voxels meanwhile.
void StudioPanels::confidence() {
  if (!controller_.session().lastSegmentation()) return;
  if (button("Confidence (K)",
             "segment again with the threshold lower and higher and the seeds moved: the voxels whose label "
             "changes are hatched on the slices, the bones listed from the least sure"))
    controller_.request(formats::makeAction(StudioActionKind::Confidence));
  const segmentation::BoundaryConfidence* c = controller_.session().confidence();
  if (!c) return;
  std::vector<segmentation::BoundaryConfidence::Bone> bones = c->bones;
  std::stable_sort(bones.begin(), bones.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
  const LabelTable& table = controller_.session().labels().table;
  ImGui::TextUnformatted("bones by confidence (doubtful voxels hatched):");
  for (const auto& bone : bones) {
    const LabelInfo* label = table.findByName(bone.name);
    ImGui::TextColored(colourOf(label ? label->color : Rgb{1, 1, 1}), "%-16s %.2f", bone.name.c_str(), bone.score);
  }
}

void StudioPanels::correct() {
  ImGui::TextUnformatted("4. Correct: what a click or drag on a slice does");
  int tool = static_cast<int>(controller_.tool());
  bool changed = ImGui::RadioButton("seeds (S)", &tool, static_cast<int>(StudioTool::Seeds));
  tooltip("a click validates the seed under it; Ctrl+click adds one");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("paint (P)", &tool, static_cast<int>(StudioTool::Paint));
  tooltip("a drag paints the current bone: one undo step per stroke");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("erase (E)", &tool, static_cast<int>(StudioTool::Erase));
  tooltip("a drag erases every bone's labels under the brush");
  changed |= ImGui::RadioButton("piece (I)", &tool, static_cast<int>(StudioTool::Piece));
  tooltip("a click gives the connected piece under it to the current bone");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("cut (C)", &tool, static_cast<int>(StudioTool::Cut));
  tooltip("a line dragged across a bone cuts it in two: the smaller side becomes a new bone");
  if (changed) controller_.setTool(static_cast<StudioTool>(tool));
  mergeBones();
  boneThreshold();
  boneMargin();
  BrushSettings& brush = controller_.brush();
  float radius = static_cast<float>(brush.radius_mm);
  if (ImGui::SliderFloat("brush", &radius, 0.5f, 50, "%.1f mm", ImGuiSliderFlags_Logarithmic)) brush.radius_mm = radius;
  tooltip("the brush's radius ([ and ] change it)");
  ImGui::Checkbox("sphere (3D)", &brush.sphere);
  tooltip("off: a disc in the slice under the mouse; on: a ball through the neighbouring slices too");
  for (const labelling::BrushMaskRow& row : labelling::brushMaskRows()) {
    BrushSettings::Mask& mask = brush.masks[row.key];
    ImGui::Checkbox(row.label, &mask.on);
    tooltip(row.help);
    if (mask.on && row.value == labelling::MaskValue::IntRange) {
      ImGui::SameLine();
      ImGui::PushID(row.key);
      ImGui::DragIntRange2(row.unit, &mask.range[0], &mask.range[1], static_cast<float>(row.panel_step), row.limits[0],
                           row.limits[1]);
      ImGui::PopID();
    }
  }
}

void StudioPanels::mergeBones() {
  const LabelTable& table = controller_.session().labels().table;
  const std::string& from = controller_.currentBone();
  if (controller_.busy() || !table.findByName(from) || table.labels.size() < 2) return;
  if (!table.findByName(merge_into_) || merge_into_ == from) merge_into_.clear();
  for (const LabelInfo& label : table.labels)
    if (merge_into_.empty() && label.name != from) merge_into_ = label.name;
  const std::string label = "Merge " + from + " into";
  if (button(label.c_str(), "every voxel of the current bone goes to the bone chosen beside; one undo step")) {
    formats::StudioAction merge = formats::makeAction(StudioActionKind::Merge);
    merge.bone = from;
    merge.into = merge_into_;
    controller_.request(merge);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##into", merge_into_.c_str())) {
    for (const LabelInfo& other : table.labels)
      if (other.name != from && ImGui::Selectable(other.name.c_str(), other.name == merge_into_))
        merge_into_ = other.name;
    ImGui::EndCombo();
  }
}

void StudioPanels::boneThreshold() {
  const std::string& bone = controller_.currentBone();
  if (controller_.busy() || !controller_.session().labels().table.findByName(bone)) return;
  if (!threshold_hu_) threshold_hu_ = controller_.session().params().bone_hu.lower;
  ImGui::SetNextItemWidth(140);
  ImGui::SliderInt("##threshold", &*threshold_hu_, -200, 1500, "%d HU");
  tooltip("the current bone's own lower bone threshold");
  ImGui::SameLine();
  const std::string label = "Regrow " + bone;
  if (button(label.c_str(),
             "grow the current bone again from its accepted seeds at this threshold; other bones keep their voxels")) {
    formats::StudioAction regrow = formats::makeAction(StudioActionKind::SetThreshold);
    regrow.bone = bone;
    regrow.lower_hu = *threshold_hu_;
    controller_.request(regrow);
  }
}

void StudioPanels::boneMargin() {
  const std::string& bone = controller_.currentBone();
  if (controller_.busy() || !controller_.session().labels().table.findByName(bone)) return;
  ImGui::SetNextItemWidth(140);
  ImGui::SliderFloat("##margin", &margin_mm_, -10, 10, "%+.1f mm");
  tooltip("grow (+) or shrink (-) the current bone's outline by this much");
  ImGui::SameLine();
  const std::string label = "Margin " + bone;
  if (button(label.c_str(), "grow the current bone into the background around it by the margin, or shrink it") &&
      margin_mm_ != 0) {
    formats::StudioAction margin = formats::makeAction(StudioActionKind::Margin);
    margin.bone = bone;
    margin.margin_mm = margin_mm_;
    controller_.request(margin);
  }
}

void StudioPanels::buildAndHandle() {
  ImGui::TextUnformatted("5. Build and handle");
  const bool ready = !controller_.busy() && !controller_.session().labels().table.labels.empty();
  if (button("Build models (M)",
             "mesh every bone (as osteon mesh) and handle them: pick, move, distances, overlaps; Esc comes back here",
             ready))
    input_.requestBuildModels();
}

void StudioPanels::viewSettings() {
  ImGui::TextUnformatted("View");
  StudioView& view = controller_.view();
  if (button("Bone (B)", "window 1000, level 400 HU")) view.setWindow(osgkit::kBoneWindow), controller_.viewChanged();
  ImGui::SameLine();
  if (button("Soft tissue (T)", "window 400, level 40 HU"))
    view.setWindow(osgkit::kSoftTissueWindow), controller_.viewChanged();
  ImGui::SameLine();
  if (button("1 / 4 views (L)", "the view the mouse was last over alone, or all four")) input_.toggleOneBig();
  osgkit::WindowLevel w = view.window();
  float window = static_cast<float>(w.window), level = static_cast<float>(w.level);
  bool changed = ImGui::SliderFloat("window", &window, 1, 4000, "%.0f HU");
  changed |= ImGui::SliderFloat("level", &level, -1000, 2000, "%.0f HU");
  if (changed) view.setWindow({window, level}), controller_.viewChanged();
  float opacity = static_cast<float>(view.overlayOpacity());
  if (ImGui::SliderFloat("labels", &opacity, 0, 1, "%.2f")) view.setOverlayOpacity(opacity), controller_.viewChanged();
  tooltip("the labels' opacity over the CT");
}

void StudioPanels::history() {
  const bool busy = controller_.busy();
  ImGui::TextUnformatted("History");
  if (button("Undo (Ctrl+Z)", "the newest step, of seeds or labels", !busy))
    controller_.request(formats::makeAction(StudioActionKind::Undo));
  ImGui::SameLine();
  if (button("Redo (Ctrl+Y)", "the step undone last", !busy))
    controller_.request(formats::makeAction(StudioActionKind::Redo));
  if (busy) return;
  const std::vector<std::string> steps = controller_.session().historyNames();
  const size_t shown = std::min<size_t>(steps.size(), 8);
  for (size_t n = steps.size() - shown; n < steps.size(); ++n) ImGui::BulletText("%s", steps[n].c_str());
  if (steps.empty()) ImGui::TextDisabled("nothing to undo");
}

void StudioPanels::saving() {
  const bool busy = controller_.busy();
  ImGui::TextUnformatted("Save");
  if (button("Save all (Ctrl+S)",
             ("labels to " + controller_.files().labels.string() + ", seeds to " + controller_.files().seeds.string() +
              ", the session to " + controller_.files().session.string())
                 .c_str(),
             !busy))
    controller_.saveAll();
  if (save_as_.empty()) {  // the work's folder, whole
    std::error_code ec;
    const std::filesystem::path labels = controller_.files().labels;
    const std::filesystem::path folder = labels.parent_path().empty() ? "." : labels.parent_path();
    save_as_ = std::filesystem::absolute(folder, ec).lexically_normal().string();
  }
  char folder[512];
  std::snprintf(folder, sizeof folder, "%s", save_as_.c_str());
  ImGui::SetNextItemWidth(-90);
  if (ImGui::InputText("##save-as", folder, sizeof folder)) save_as_ = folder;
  tooltip("the folder Save as… saves into");
  ImGui::SameLine();
  if (button("Save as…", "everything saved into the folder beside; it keeps the work from now on", !busy))
    controller_.saveAllIn(save_as_);
}

void StudioPanels::statusLine() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeightPx));
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusHeightPx));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(controller_.status().c_str());
  if (!input_.cursorText().empty()) {
    ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20, display.x - 520));
    ImGui::TextUnformatted(input_.cursorText().c_str());
  }
  ImGui::End();
}

void StudioPanels::help() {
  ImGui::SetNextWindowPos(ImVec2(20, 20), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Keys and mouse", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  if (ImGui::BeginTable("help", 2)) {
    for (const StudioInput::HelpRow& line : StudioInput::helpRows()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (*line.does == 0) {
        ImGui::TextColored({0.55f, 0.75f, 1, 1}, "%s", line.input);
        continue;
      }
      ImGui::TextUnformatted(line.input);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(line.does);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace osteon::studio_app
