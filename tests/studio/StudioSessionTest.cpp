// The studio's session without a window, on the default knee phantom: from no
// seeds to validated labels by a script, one undo history across seeds and
// labels, seeds that reopen with their states, and a log that replays the
// session voxel for voxel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <optional>

#include "formats/MarkupsJson.h"
#include "phantom/KneePhantom.h"
#include "studio/StudioSession.h"
#include "support/TempDir.h"
#include "support/VolumeChecks.h"

namespace osteon::studio {
namespace {

using formats::StudioAction;
using Kind = formats::StudioActionKind;

const phantom::KneePhantom& knee() {
  static const phantom::KneePhantom phantom = std::move(*phantom::makeKneePhantom(phantom::PhantomParams{}));
  return phantom;
}

StudioAction act(Kind kind, Vec3 at = {0, 0, 0}, double radius_mm = 0, std::string bone = "") {
  return formats::makeAction(kind, at, radius_mm, std::move(bone));
}

// Find seeds, then accept the candidates near one point on each bone's shaft, as
// a user clicks them (the points and radii are the main job's studio script, scripts/demo.sh).
std::vector<StudioAction> acceptOnePointPerBone() {
  return {act(Kind::FindSeeds),
          act(Kind::AcceptNear, {-7.4, -11.6, 20.8}, 20, "femur"),
          act(Kind::AcceptNear, {-2.5, -14.9, -25.8}, 30, "tibia"),
          act(Kind::AcceptNear, {-32.9, 24.3, -45}, 10, "fibula"),
          act(Kind::AcceptNear, {-2.8, -34.4, 19.3}, 15, "patella"),
          act(Kind::Segment)};
}

std::unique_ptr<StudioSession> openKnee() {
  auto session = StudioSession::open(knee().ct, segmentation::SegmentationParams{});
  EXPECT_TRUE(session) << session.error().message;
  return std::move(*session);
}

double diceOf(const StudioSession& session, const std::string& bone) {
  const LabelInfo* mine = session.labels().table.findByName(bone);
  const LabelInfo* truth = knee().truth.table.findByName(bone);
  if (!mine || !truth) return 0;
  return test::dice(session.labels().image, mine->value, knee().truth.image, truth->value);
}

// The session after acceptOnePointPerBone(), scripted once per process (ctest
// runs this suite in one process: tests/CMakeLists.txt, ONE_PROCESS) and what it
// said at each step. The tests only add steps after the script's.
struct Scripted {
  std::unique_ptr<StudioSession> session;
  std::vector<std::string> said;
};
Scripted& scripted() {
  static Scripted s = [] {
    Scripted out;
    out.session = openKnee();
    EXPECT_TRUE(runStudioScript(*out.session, acceptOnePointPerBone(), "knee.studio.json",
                                [&](const std::string& line) { out.said.push_back(line); }));
    return out;
  }();
  return s;
}

TEST(StudioSession, FromNoSeedsToEveryBoneByAcceptingCandidatesNearOnePointEach) {
  StudioSession* session = scripted().session.get();
  const std::vector<std::string>& said = scripted().said;
  ASSERT_EQ(said.size(), 6u);
  EXPECT_EQ(said[5].rfind("step 6 (segment): segment: 4 bones, ", 0), 0u) << said[5];
  for (const char* bone : {"femur", "tibia", "fibula", "patella"}) {
    const double d = diceOf(*session, bone);
    std::printf("studio, accepted candidates: %s Dice %.4f\n", bone, d);
    ::testing::Test::RecordProperty(std::string("dice_") + bone, std::to_string(d));
    EXPECT_GE(d, std::string(bone) == "femur" || std::string(bone) == "tibia" ? 0.97 : 0.95) << bone;
  }

  // The seeds saved with their states reopen in a new session as they were.
  test::TempDir dir;
  StudioAction save = act(Kind::SaveSeeds);
  save.path = dir / "knee.mrk.json";
  ASSERT_TRUE(session->perform(save));
  auto reopened = StudioSession::open(knee().ct, segmentation::SegmentationParams{});
  ASSERT_TRUE(reopened);
  StudioAction open = act(Kind::OpenSeeds);
  open.path = save.path;
  ASSERT_TRUE((*reopened)->perform(open));
  const auto before = session->seeds().allAsLists(), after = (*reopened)->seeds().allAsLists();
  ASSERT_EQ(after.size(), before.size());
  for (size_t l = 0; l < before.size(); ++l) {
    EXPECT_EQ(after[l].name, before[l].name);
    EXPECT_EQ(after[l].states, before[l].states) << before[l].name;
    ASSERT_EQ(after[l].points_lps_mm.size(), before[l].points_lps_mm.size()) << before[l].name;
    for (size_t p = 0; p < before[l].points_lps_mm.size(); ++p)
      EXPECT_LT(norm(after[l].points_lps_mm[p] - before[l].points_lps_mm[p]), 1e-9);
  }
}

TEST(StudioSession, OneUndoHistoryAcrossSeedsAndLabelsAndALogThatReplaysVoxelForVoxel) {
  StudioSession* session = scripted().session.get();
  ASSERT_EQ(session->log().size(), 6u) << "the scripted steps only";
  const LabelImage segmented = session->labels().image;
  const Vec3 femur = knee().interior_seeds[0].points_lps_mm[0];
  auto painted = session->perform(act(Kind::Paint, femur + Vec3{0, 0, 30}, 3, "patella"));
  ASSERT_TRUE(painted) << painted.error().message;
  ASSERT_TRUE(session->perform(act(Kind::AddSeed, femur, 0, "femur")));  // a seed step after a label step
  EXPECT_EQ(session->historyNames().size(), 8u);
  EXPECT_EQ(session->historyNames()[6], *painted);
  EXPECT_EQ(session->historyNames()[7], "add a seed to femur");

  ASSERT_TRUE(session->perform(act(Kind::Undo)));  // the seed, then the paint
  EXPECT_EQ(session->seeds().acceptedBones()[0].points_lps_mm.size(), 48u);
  EXPECT_NE(session->labels().image.voxels, segmented.voxels);
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, segmented.voxels);
  ASSERT_TRUE(session->perform(act(Kind::Redo)));  // the paint again
  EXPECT_NE(session->labels().image.voxels, segmented.voxels);
  auto erased = session->perform(act(Kind::Erase, femur + Vec3{0, 0, 30}, 1.5));  // a new step: no more redo
  ASSERT_TRUE(erased);
  EXPECT_FALSE(session->perform(act(Kind::Redo)));

  // The log (seeds, segment, paint, add, undo, undo, redo, erase), saved in a
  // session file and replayed on the CT.
  ASSERT_EQ(session->log().size(), 12u);
  test::TempDir dir;
  ASSERT_TRUE(session->saveSession(dir / "knee.session.json"));
  auto saved = formats::readStudioSession(dir / "knee.session.json");
  ASSERT_TRUE(saved) << saved.error().message;
  ASSERT_EQ(saved->log.size(), 12u);
  EXPECT_TRUE(checkSameCt(saved->ct, fingerprintOf(knee().ct, saved->ct.path), "knee.session.json"));
  auto replay = openKnee();
  ASSERT_TRUE(runStudioScript(*replay, saved->log, "knee.session.json", {}));
  EXPECT_EQ(replay->labels().image.voxels, session->labels().image.voxels);
  EXPECT_EQ(replay->historyNames(), session->historyNames());

  // Reopened on a CT that is not the session's own, it is refused by name.
  CtVolume changed = knee().ct;
  changed.voxels[12345] += 1;
  const Status refused = checkSameCt(saved->ct, fingerprintOf(changed, "knee.nrrd"), "knee.session.json");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("knee.session.json: its CT"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("has changed"), std::string::npos) << refused.error().message;
}

// The truth's bone at a seed's voxel or, at a bone's blurred edge, beside it in its
// slice; empty when none is within 2 pixels.
std::string truthBoneAt(const Index3& v) {
  const LabelImage& truth = knee().truth.image;
  for (int r = 0; r <= 2; ++r)
    for (int64_t dj = -r; dj <= r; ++dj)
      for (int64_t di = -r; di <= r; ++di) {
        const Index3 q{v[0] + di, v[1] + dj, v[2]};
        if (!truth.geometry.contains(q) || truth.at(q[0], q[1], q[2]) == 0) continue;
        return knee().truth.table.findByValue(truth.at(q[0], q[1], q[2]))->name;
      }
  return std::string();
}

// Runs last in the suite's process: it adds seed steps to the scripted session
// and takes every one back.
TEST(StudioSession, SeedsGoInABoxOrAsAConnectedGroupAndAreMovedAndDeletedEachAsOneUndoStep) {
  StudioSession* session = scripted().session.get();
  const segmentation::SeedSession& seeds = session->seeds();
  const auto all_before = seeds.allAsLists();
  const size_t steps_before = session->historyNames().size();
  auto truthName = [&](size_t id) { return truthBoneAt(seeds.seed(id)->seed.voxel); };
  auto stateOf = [&](size_t id) { return seeds.seed(id)->state; };

  // A connected group from a femur candidate halfway up the femur's candidates.
  std::vector<size_t> femur_candidates;
  for (size_t id : seeds.ids())
    if (stateOf(id) == SeedState::Candidate && truthName(id) == "femur") femur_candidates.push_back(id);
  ASSERT_GT(femur_candidates.size(), 10u);
  std::sort(femur_candidates.begin(), femur_candidates.end(),
            [&](size_t a, size_t b) { return seeds.seed(a)->seed.slice < seeds.seed(b)->seed.slice; });
  const size_t start = femur_candidates[femur_candidates.size() / 2];
  auto grouped = session->perform(act(Kind::AcceptGroup, seeds.seed(start)->seed.lps_mm, 1e-3, "group"));
  ASSERT_TRUE(grouped) << grouped.error().message;
  std::vector<size_t> group;
  for (size_t id : seeds.ids())
    if (stateOf(id) == SeedState::Accepted && seeds.seed(id)->bone == "group") group.push_back(id);
  size_t in_femur = 0;
  std::map<std::string, int> by_truth;
  for (size_t id : group) in_femur += truthName(id) == "femur", ++by_truth[truthName(id)];
  for (auto& [name, n] : by_truth) std::printf("  group in '%s': %d\n", name.c_str(), n);
  std::printf("accept_group from a femur candidate: %zu seeds, %zu in the femur, of %zu femur candidates\n",
              group.size(), in_femur, femur_candidates.size());
  EXPECT_EQ(in_femur, group.size()) << "the group leaves the femur";
  EXPECT_GE(group.size(), femur_candidates.size() / 2) << "the group stops short of the femur's candidates";
  EXPECT_EQ(*grouped, "accept " + std::to_string(group.size()) + " seeds into group");

  // A box about a candidate left: exactly the candidates inside it accepted.
  std::optional<Vec3> left;
  for (size_t id : seeds.ids())
    if (!left && stateOf(id) == SeedState::Candidate) left = seeds.seed(id)->seed.lps_mm;
  ASSERT_TRUE(left);
  const Vec3 at = *left;
  const Vec3 lo = at - Vec3{30, 30, 10}, hi = at + Vec3{30, 30, 10};
  const auto boxed = seeds.inBox(lo, hi, SeedState::Candidate);
  ASSERT_FALSE(boxed.empty());
  StudioAction box = act(Kind::AcceptInBox, lo, 0, "box");
  box.to_lps_mm = hi;
  ASSERT_TRUE(session->perform(box));
  EXPECT_EQ(seeds.inBox(lo, hi, SeedState::Candidate).size(), 0u);
  size_t in_box_bone = 0;
  for (size_t id : seeds.ids()) in_box_bone += stateOf(id) == SeedState::Accepted && seeds.seed(id)->bone == "box";
  EXPECT_EQ(in_box_bone, boxed.size());
  StudioAction discard_box = act(Kind::DiscardInBox, lo);
  discard_box.to_lps_mm = hi;
  ASSERT_TRUE(session->perform(discard_box));
  for (size_t id : seeds.inBox(lo, hi)) EXPECT_EQ(stateOf(id), SeedState::Discarded);
  StudioAction empty_box = act(Kind::AcceptInBox, Vec3{1e4, 1e4, 1e4}, 0, "box");
  empty_box.to_lps_mm = Vec3{1e4 + 1, 1e4 + 1, 1e4 + 1};
  EXPECT_FALSE(session->perform(empty_box));

  // Move one seed 5 mm along x; delete another.
  const size_t count_before = seeds.ids().size();
  StudioAction move = act(Kind::MoveSeed, at, 1e-3);
  move.to_lps_mm = at + Vec3{5, 0, 0};
  ASSERT_TRUE(session->perform(move));
  EXPECT_TRUE(seeds.near(at, 1e-3).empty());
  EXPECT_EQ(seeds.near(at + Vec3{5, 0, 0}, 1e-6).size(), 1u);
  const Vec3 other = seeds.seed(start)->seed.lps_mm;
  ASSERT_TRUE(session->perform(act(Kind::DeleteNear, other, 1e-3)));
  EXPECT_EQ(seeds.ids().size(), count_before - 1);
  EXPECT_FALSE(seeds.seed(start));

  // Five steps (group, box, discard, move, delete; the empty box was refused), each one undo.
  ASSERT_EQ(session->historyNames().size(), steps_before + 5);
  for (int n = 0; n < 5; ++n) ASSERT_TRUE(session->perform(act(Kind::Undo)));
  const auto all_after = seeds.allAsLists();
  ASSERT_EQ(all_after.size(), all_before.size());
  for (size_t l = 0; l < all_before.size(); ++l) {
    EXPECT_EQ(all_after[l].name, all_before[l].name);
    EXPECT_EQ(all_after[l].states, all_before[l].states);
    EXPECT_EQ(all_after[l].points_lps_mm, all_before[l].points_lps_mm) << all_before[l].name;
  }
}

// After the seed steps' test (it leaves the session as it found it): one bone
// grown again at thresholds of its own, every other bone's voxels untouched.
TEST(StudioSession, OneBonesOwnThresholdRegrowsOnlyItAndUndoRestoresEveryVoxel) {
  StudioSession* session = scripted().session.get();
  const LabelImage before = session->labels().image;
  const uint8_t femur = session->labels().table.findByName("femur")->value;
  auto count = [&](const LabelImage& image, uint8_t value) {
    return std::count(image.voxels.begin(), image.voxels.end(), value);
  };
  auto othersUnchanged = [&] {
    for (size_t v = 0; v < before.voxels.size(); ++v)
      if (before.voxels[v] != femur && before.voxels[v] != 0 && session->labels().image.voxels[v] != before.voxels[v])
        return false;
    return true;
  };
  StudioAction low = act(Kind::SetThreshold, {0, 0, 0}, 0, "femur");
  low.lower_hu = 300;
  auto lowered = session->perform(low);
  ASSERT_TRUE(lowered) << lowered.error().message;
  const int64_t at_300 = count(session->labels().image, femur);
  EXPECT_TRUE(othersUnchanged());
  StudioAction high = low;
  high.lower_hu = 1000;
  auto raised = session->perform(high);
  ASSERT_TRUE(raised) << raised.error().message;
  const int64_t at_1000 = count(session->labels().image, femur);
  EXPECT_TRUE(othersUnchanged());
  std::printf("femur voxels: %lld segmented (500 HU), %lld regrown at 300 HU, %lld at 1000 HU\n",
              static_cast<long long>(count(before, femur)), static_cast<long long>(at_300),
              static_cast<long long>(at_1000));
  EXPECT_GT(at_300, count(before, femur) / 2);
  EXPECT_LT(at_1000, at_300) << "a higher threshold grew more";
  EXPECT_NE(raised->find("threshold femur at 1000 HU: "), std::string::npos) << *raised;

  StudioAction none = low;
  none.bone = "ulna";
  EXPECT_FALSE(session->perform(none));
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, before.voxels);
}

// The threshold brush: a sphere across the femur's cortex and marrow painted as the
// patella only where the CT reads 700 … 3071 HU, so the cortex under the brush
// changes and the marrow beside it does not; undo puts every voxel back.
TEST(StudioSession, AThresholdBrushPaintsOnlyTheVoxelsInItsHuRange) {
  StudioSession* session = scripted().session.get();
  const LabelImage before = session->labels().image;
  const CtVolume& ct = session->ct().smoothed;
  const uint8_t patella = session->labels().table.findByName("patella")->value;
  StudioAction dab = act(Kind::Paint, {-7.4, -11.6, 20.8}, 12, "patella");
  dab.brush_masks["hu_range"] = {700, 3071};
  auto painted = session->perform(dab);
  ASSERT_TRUE(painted) << painted.error().message;
  EXPECT_NE(painted->find("paint patella within 700 … 3071 HU, "), std::string::npos) << *painted;
  int64_t changed = 0, changed_outside_range = 0, in_range_left = 0;
  for (size_t v = 0; v < before.voxels.size(); ++v) {
    const bool now_patella = session->labels().image.voxels[v] == patella;
    if (now_patella && before.voxels[v] != patella) {
      ++changed;
      changed_outside_range += ct.voxels[v] < 700;
    }
  }
  const StudioAction plain = [&] {
    StudioAction a = dab;
    a.brush_masks.clear();
    return a;
  }();
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, before.voxels);
  auto unmasked = session->perform(plain);
  ASSERT_TRUE(unmasked) << unmasked.error().message;
  for (size_t v = 0; v < before.voxels.size(); ++v)
    in_range_left += session->labels().image.voxels[v] == patella && before.voxels[v] != patella && ct.voxels[v] < 700;
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, before.voxels);
  std::printf("threshold brush: %lld voxels painted at 700 HU and above; the plain brush also took %lld below\n",
              static_cast<long long>(changed), static_cast<long long>(in_range_left));
  EXPECT_GT(changed, 100);
  EXPECT_EQ(changed_outside_range, 0);
  EXPECT_GT(in_range_left, 100) << "the brush did not reach below 700 HU: the mask was not tested";
}

// Sparing other bones: a sphere over the femur's edge painted as the patella changes
// the background under it and not one femur voxel; with the threshold brush too,
// both limit it and the step names both.
TEST(StudioSession, PaintSparingOtherBonesLeavesTheirVoxelsAndCombinesWithTheThresholdBrush) {
  StudioSession* session = scripted().session.get();
  const LabelImage before = session->labels().image;
  const CtVolume& ct = session->ct().smoothed;
  const uint8_t patella = session->labels().table.findByName("patella")->value;
  const uint8_t femur = session->labels().table.findByName("femur")->value;
  StudioAction dab = act(Kind::Paint, {-7.4, -11.6, 20.8}, 12, "patella");
  auto changes = [&] {
    int64_t background = 0, other_bones = 0, below_700 = 0;
    for (size_t v = 0; v < before.voxels.size(); ++v) {
      if (session->labels().image.voxels[v] != patella || before.voxels[v] == patella) continue;
      (before.voxels[v] == 0 ? background : other_bones) += 1;
      below_700 += ct.voxels[v] < 700;
    }
    return std::array<int64_t, 3>{background, other_bones, below_700};
  };
  ASSERT_TRUE(session->perform(dab));
  const auto plain = changes();
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  dab.brush_masks["spare_other_bones"] = {0, 0};
  auto spared = session->perform(dab);
  ASSERT_TRUE(spared) << spared.error().message;
  EXPECT_NE(spared->find("paint patella sparing other bones, "), std::string::npos) << *spared;
  const auto sparing = changes();
  for (size_t v = 0; v < before.voxels.size(); ++v) {
    if (before.voxels[v] == femur) {
      ASSERT_EQ(session->labels().image.voxels[v], femur) << "voxel " << v;
    }
  }
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  dab.brush_masks["hu_range"] = {700, 3071};
  auto both = session->perform(dab);
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_NE(both->find("paint patella within 700 … 3071 HU, sparing other bones, "), std::string::npos) << *both;
  const auto both_changes = changes();
  ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, before.voxels);
  std::printf(
      "plain brush: %lld background + %lld of other bones; sparing: %lld + %lld; with >= 700 HU too: %lld + %lld\n",
      static_cast<long long>(plain[0]), static_cast<long long>(plain[1]), static_cast<long long>(sparing[0]),
      static_cast<long long>(sparing[1]), static_cast<long long>(both_changes[0]),
      static_cast<long long>(both_changes[1]));
  EXPECT_GT(plain[1], 100) << "the brush took no other bone's voxels: the mask was not tested";
  EXPECT_EQ(sparing[1], 0);
  EXPECT_EQ(sparing[0], plain[0]);
  EXPECT_EQ(both_changes[1], 0);
  EXPECT_EQ(both_changes[2], 0);
  EXPECT_GT(both_changes[0], 0);
  EXPECT_LT(both_changes[0], sparing[0]);
}

// Every action of the script format reaches a handler of the session, or is refused
// as the view's: none is an unknown action.
TEST(StudioSession, EveryActionOfTheScriptFormatHasAHandler) {
  test::TempDir dir;
  phantom::PhantomParams small;
  small.size = {96, 96, 48};
  const auto tiny = phantom::makeKneePhantom(small);
  ASSERT_TRUE(tiny) << tiny.error().message;
  auto session = StudioSession::open(tiny->ct, segmentation::SegmentationParams{});
  ASSERT_TRUE(session) << session.error().message;
  for (const formats::StudioActionRow& row : formats::studioActionRows()) {
    if (row.kind == Kind::FindSeeds || row.has(formats::kRunsLong)) continue;  // their handlers are run above
    StudioAction action = act(row.kind);
    action.path = dir.path() / (std::string(row.name) + ".out");  // open_seeds: no such file
    auto said = (*session)->perform(action);
    if (said) continue;
    EXPECT_NE(said.error().kind, ErrorKind::Internal) << row.name << ": " << said.error().message;
    if (row.has(formats::kViewAction)) {
      EXPECT_NE(said.error().message.find("is the view's"), std::string::npos) << row.name;
    }
  }
}

// After the threshold test (it leaves the session as it found it): a seed added
// to one bone, and segment grows that bone alone, as the full pipeline would.
TEST(StudioSession, SegmentAfterOneBonesSeedsChangedGrowsOnlyThatBone) {
  StudioSession* session = scripted().session.get();
  const LabelImage start = session->labels().image;
  const size_t steps = session->historyNames().size();
  StudioAction full = act(Kind::Segment);
  full.full = true;
  ASSERT_TRUE(session->perform(full));  // the labels as a segmentation leaves them (earlier tests edited them)
  const LabelImage before = session->labels().image;
  const uint8_t fibula = session->labels().table.findByName("fibula")->value;
  const Vec3 inside_fibula = knee().interior_seeds[2].points_lps_mm[0];
  ASSERT_EQ(knee().interior_seeds[2].name, "fibula");
  ASSERT_TRUE(session->perform(act(Kind::AddSeed, inside_fibula, 0, "fibula")));

  auto segmented = session->perform(act(Kind::Segment));
  ASSERT_TRUE(segmented) << segmented.error().message;
  EXPECT_EQ(segmented->rfind("segment: fibula grown again, the other 3 bones as they were: ", 0), 0u) << *segmented;
  for (size_t v = 0; v < before.voxels.size(); ++v) {
    if (before.voxels[v] == 0 || before.voxels[v] == fibula) continue;
    ASSERT_EQ(session->labels().image.voxels[v], before.voxels[v]) << "another bone's voxel " << v << " changed";
  }
  const double truth_dice = diceOf(*session, "fibula");
  const LabelImage alone = session->labels().image;

  auto everything = session->perform(full);
  ASSERT_TRUE(everything) << everything.error().message;
  EXPECT_EQ(everything->rfind("segment: 4 bones, ", 0), 0u) << *everything;
  const double same_as_full = test::dice(alone, fibula, session->labels().image, fibula);
  std::printf("fibula grown alone: Dice %.4f against the truth, %.4f against the full pipeline's\n", truth_dice,
              same_as_full);
  EXPECT_GE(truth_dice, 0.95);
  EXPECT_GE(same_as_full, 0.98);

  // Undone: the full segment, the fibula's, the seed, and the first full segment
  // if it changed anything (the earlier tests left the segmentation's labels).
  while (session->historyNames().size() > steps) ASSERT_TRUE(session->perform(act(Kind::Undo)));
  EXPECT_EQ(session->labels().image.voxels, start.voxels);
}

// Confidence on a small knee: refused before a segment, then every bone scored
// and the doubtful voxels at its outline, until the labels change.
TEST(StudioSessionConfidence, ScoresEveryBoneAndMarksDoubtUntilTheLabelsChange) {
  phantom::PhantomParams p;
  p.size = {160, 160, 80};
  const auto small = phantom::makeKneePhantom(p);
  ASSERT_TRUE(small) << small.error().message;
  auto opened = StudioSession::open(small->ct, segmentation::SegmentationParams{});
  ASSERT_TRUE(opened) << opened.error().message;
  StudioSession& session = **opened;
  const auto refused = session.perform(act(Kind::Confidence));
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("segment first"), std::string::npos) << refused.error().message;
  for (const BoneSeeds& bone : small->interior_seeds)
    ASSERT_TRUE(session.perform(act(Kind::AddSeed, bone.points_lps_mm.front(), 0, bone.name)));
  ASSERT_TRUE(session.perform(act(Kind::Segment)));
  EXPECT_EQ(session.confidence(), nullptr);
  const auto said = session.perform(act(Kind::Confidence));
  ASSERT_TRUE(said) << said.error().message;
  EXPECT_EQ(said->rfind("confidence of 4 bones from 5 runs: the lowest ", 0), 0u) << *said;
  const segmentation::BoundaryConfidence* c = session.confidence();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->bones.size(), 4u);
  for (const auto& bone : c->bones) {
    EXPECT_GT(bone.score, 0.5) << bone.name;
    EXPECT_LE(bone.score, 1.0) << bone.name;
  }
  // The doubt lies at the bones' outlines: every doubtful voxel is a bone's or touches one.
  const LabelImage& labels = session.labels().image;
  const VolumeGeometry& g = labels.geometry;
  int64_t doubtful = 0, away_from_bone = 0;
  for (int64_t v = 0; v < g.voxelCount(); ++v) {
    if (c->percent.voxels[static_cast<size_t>(v)] == 100) continue;
    ++doubtful;
    bool near = labels.voxels[static_cast<size_t>(v)] != 0;
    const Index3 i = g.indexOf(v);
    for (int64_t dz = -2; dz <= 2 && !near; ++dz)
      for (int64_t dy = -2; dy <= 2 && !near; ++dy)
        for (int64_t dx = -2; dx <= 2 && !near; ++dx) {
          const Index3 q{i[0] + dx, i[1] + dy, i[2] + dz};
          near = q[0] >= 0 && q[1] >= 0 && q[2] >= 0 && q[0] < g.size[0] && q[1] < g.size[1] && q[2] < g.size[2] &&
                 labels.voxels[static_cast<size_t>(g.offset(q[0], q[1], q[2]))] != 0;
        }
    away_from_bone += !near;
  }
  EXPECT_GT(doubtful, 0);
  EXPECT_EQ(away_from_bone, 0);
  // The first bone's deepest point painted as the second bone: a change of the labels.
  ASSERT_TRUE(session.perform(
      act(Kind::Paint, small->interior_seeds.front().points_lps_mm.front(), 3, small->interior_seeds[1].name)));
  EXPECT_EQ(session.confidence(), nullptr) << "stale once the labels change";
  EXPECT_EQ(session.log().back().kind, Kind::Paint);
  EXPECT_EQ(session.log()[session.log().size() - 2].kind, Kind::Confidence) << "logged, so a replay shows it too";
}

}  // namespace
}  // namespace osteon::studio
