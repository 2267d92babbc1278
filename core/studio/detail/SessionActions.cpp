#include "detail/SessionActions.h"

#include <algorithm>
#include <cstdio>

#include "formats/MarkupsJson.h"
#include "io/LabelVolumeIO.h"
#include "studio/StudioSession.h"

namespace osteon::studio {
namespace {

using formats::StudioAction;
using A = formats::StudioActionKind;

std::string point(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f)", p[0], p[1], p[2]);
  return text;
}

std::string within(const StudioAction& a) { return std::to_string(a.radius_mm) + " mm of " + point(a.at_lps_mm); }

std::string inTheBox(const StudioAction& a) {
  return "in the box from " + point(a.at_lps_mm) + " to " + point(a.to_lps_mm);
}

labelling::BrushStroke strokeOf(const StudioAction& a) {
  return {a.at_lps_mm, a.radius_mm, a.disc ? labelling::BrushShape::Disc : labelling::BrushShape::Sphere, a.axis,
          a.path_lps_mm};
}

}  // namespace

Expected<std::string> SessionActions::run(StudioSession& session, const StudioAction& action,
                                          const ProgressFn& progress) {
  const auto row = std::find_if(rows().begin(), rows().end(), [&](const Row& r) { return r.kind == action.kind; });
  if (row != rows().end()) return row->run(session, action, progress);
  if (formats::isViewAction(action.kind))
    return badInput(std::string(formats::actionName(action.kind)) + " is the view's, not the session's");
  return internalError("unknown studio action");
}

bool SessionActions::handles(formats::StudioActionKind kind) {
  return std::any_of(rows().begin(), rows().end(), [&](const Row& r) { return r.kind == kind; });
}

const std::vector<SessionActions::Row>& SessionActions::rows() {
  static const std::vector<Row> rows = [] {
    std::vector<Row> all = seedActions();
    for (auto part : {seedEdits(), labelActions(), historyAndSaves()}) all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return rows;
}

// The seeds found, accepted and discarded: each one undo step of the seed session.
std::vector<SessionActions::Row> SessionActions::seedActions() {
  // The seeds' change noted as a step, named as the seed session names it.
  [[maybe_unused]] static constexpr auto step = [](StudioSession& session,
                                                   const auto& change) -> Expected<std::string> {
    const size_t before = session.seeds_->undoCount();
    if (Status s = change(); !s) return s.error();
    session.noteStep(StudioSession::Kind::Seeds, before);
    return session.seeds_->nextUndo().value_or("nothing changed");
  };
  // The change made to the seeds found, or an error naming what was not found.
  [[maybe_unused]] static constexpr auto onFound = [](StudioSession& session, const std::vector<size_t>& ids,
                                                      const std::string& none, const auto& change) {
    return ids.empty() ? Expected<std::string>(badInput(none)) : step(session, [&] { return change(ids); });
  };
  return {
      {A::FindSeeds,
       [](auto& s, const auto&, const auto& progress) -> Expected<std::string> {
         const size_t before = s.seeds_->undoCount();
         const size_t found =
             s.seeds_->addCandidates(segmentation::findAllSeeds(s.ct_, s.search_params_, nullptr, progress));
         s.noteStep(StudioSession::Kind::Seeds, before);
         return "find seeds: " + std::to_string(found) + " candidates";
       }},
      {A::AcceptNear,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         return onFound(s, s.seeds_->near(a.at_lps_mm, a.radius_mm, SeedState::Candidate),
                        "no candidate seed within " + within(a),
                        [&](const auto& ids) { return s.seeds_->accept(ids, a.bone); });
       }},
      {A::DiscardNear,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         return onFound(s, s.seeds_->near(a.at_lps_mm, a.radius_mm), "no seed within " + within(a),
                        [&](const auto& ids) { return s.seeds_->discard(ids); });
       }},
      {A::AcceptInBox,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         return onFound(s, s.seeds_->inBox(a.at_lps_mm, a.to_lps_mm, SeedState::Candidate),
                        "no candidate seed " + inTheBox(a),
                        [&](const auto& ids) { return s.seeds_->accept(ids, a.bone); });
       }},
      {A::DiscardInBox,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         return onFound(s, s.seeds_->inBox(a.at_lps_mm, a.to_lps_mm), "no seed " + inTheBox(a),
                        [&](const auto& ids) { return s.seeds_->discard(ids); });
       }},
      {A::AssignInBox,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         std::vector<size_t> ids;
         for (size_t id : s.seeds_->inBox(a.at_lps_mm, a.to_lps_mm))
           if (s.seeds_->seed(id)->state != SeedState::Discarded) ids.push_back(id);
         return onFound(s, ids, "no candidate or accepted seed " + inTheBox(a),
                        [&](const auto& found) { return s.seeds_->accept(found, a.bone); });
       }},
      {A::AcceptGroup,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         const auto nearest = s.seeds_->nearest(a.at_lps_mm, a.radius_mm);
         if (!nearest) return badInput("no seed within " + within(a));
         return step(s, [&] { return s.seeds_->accept(s.seeds_->connectedGroup(*nearest), a.bone); });
       }},
  };
}

// The seeds moved, deleted, added and opened: each one undo step of the seed session.
std::vector<SessionActions::Row> SessionActions::seedEdits() {
  // The seeds' change noted as a step, named as the seed session names it.
  [[maybe_unused]] static constexpr auto step = [](StudioSession& session,
                                                   const auto& change) -> Expected<std::string> {
    const size_t before = session.seeds_->undoCount();
    if (Status s = change(); !s) return s.error();
    session.noteStep(StudioSession::Kind::Seeds, before);
    return session.seeds_->nextUndo().value_or("nothing changed");
  };
  return {
      {A::MoveSeed,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         const auto nearest = s.seeds_->nearest(a.at_lps_mm, a.radius_mm);
         if (!nearest) return badInput("no seed within " + within(a));
         return step(s, [&] { return s.seeds_->move(*nearest, a.to_lps_mm); });
       }},
      {A::DeleteNear,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         const auto ids = s.seeds_->near(a.at_lps_mm, a.radius_mm);
         if (ids.empty()) return badInput("no seed within " + within(a));
         return step(s, [&] { return s.seeds_->remove(ids); });
       }},
      {A::AddSeed,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         return step(s, [&] {
           auto id = s.seeds_->addSeed(a.at_lps_mm, a.bone);
           return id ? Status{} : Status(id.error());
         });
       }},
      {A::OpenSeeds,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         auto lists = formats::readSeeds(a.path);
         if (!lists) return lists.error();
         return step(s, [&] { return s.seeds_->load(*lists); });
       }},
  };
}

// The labels' actions: each one undo step of the label editor.
std::vector<SessionActions::Row> SessionActions::labelActions() {
  // The label edit noted as a step, named as the editor names it.
  [[maybe_unused]] static constexpr auto step = [](StudioSession& session, const auto& edit) -> Expected<std::string> {
    const size_t before = session.labels_.undoCount();
    auto edited = edit();
    return session.labelStepSaid(std::move(edited), before);
  };
  return {
      {A::Segment, [](auto& s, const auto& a, const auto& progress) { return s.segment(a, progress); }},
      {A::Confidence, [](auto& s, const auto&, const auto& progress) { return s.computeConfidence(progress); }},
      {A::AddBone, [](auto& s, const auto& a,
                      const auto&) { return step(s, [&] { return s.labels_.addBone(a.bone, a.colour); }); }},
      {A::Paint,
       [](auto& s, const auto& a, const auto&) {
         const auto mask = labelling::combinedMask(a.brush_masks, {s.ct_.smoothed, s.labels_.labels(), a.bone});
         return step(s, [&] { return s.labels_.paint(strokeOf(a), a.bone, mask); });
       }},
      {A::Erase, [](auto& s, const auto& a,
                    const auto&) { return step(s, [&] { return s.labels_.erase(strokeOf(a), a.bone); }); }},
      {A::AssignPiece, [](auto& s, const auto& a,
                          const auto&) { return step(s, [&] { return s.labels_.assignPiece(a.at_lps_mm, a.bone); }); }},
      {A::Merge,
       [](auto& s, const auto& a, const auto&) { return step(s, [&] { return s.labels_.merge(a.bone, a.into); }); }},
      {A::Margin, [](auto& s, const auto& a,
                     const auto&) { return step(s, [&] { return s.labels_.margin(a.bone, a.margin_mm); }); }},
      {A::Split,
       [](auto& s, const auto& a, const auto&) {
         return step(s, [&] { return s.labels_.split(a.bone, a.at_lps_mm, a.to_lps_mm, a.axis, a.new_bone); });
       }},
      {A::SetThreshold, [](auto& s, const auto& a, const auto& progress) { return s.regrowAtThreshold(a, progress); }},
  };
}

// Undo, redo and the saves.
std::vector<SessionActions::Row> SessionActions::historyAndSaves() {
  return {
      {A::Undo,
       [](auto& s, const auto&, const auto&) -> Expected<std::string> {
         const auto names = s.historyNames();
         if (!s.undo()) return badInput("nothing to undo");
         return "undo: " + names.back();
       }},
      {A::Redo,
       [](auto& s, const auto&, const auto&) -> Expected<std::string> {
         if (!s.redo()) return badInput("nothing to redo");
         return "redo: " + s.historyNames().back();
       }},
      {A::SaveLabels,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         const LabelledVolume& labels = s.labels();
         if (labels.table.labels.empty()) return badInput(a.path.string() + ": no bones to save yet: segment first");
         if (Status saved = io::writeLabelVolume(labels, a.path); !saved) return saved.error();
         return "saved " + std::to_string(labels.table.labels.size()) + " bones to " + a.path.string();
       }},
      {A::SaveSeeds,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         if (Status saved = formats::writeSeeds(s.seeds_->allAsLists(), a.path); !saved) return saved.error();
         return "saved " + std::to_string(s.seeds_->ids().size()) + " seeds to " + a.path.string();
       }},
      {A::SaveLog,
       [](auto& s, const auto& a, const auto&) -> Expected<std::string> {
         if (Status saved = formats::writeStudioScript(s.log_, a.path); !saved) return saved.error();
         return "saved the log of " + std::to_string(s.log_.size()) + " actions to " + a.path.string();
       }},
  };
}

}  // namespace osteon::studio
