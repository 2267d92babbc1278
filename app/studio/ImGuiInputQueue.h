#pragma once
// Mouse button presses and releases kept for Dear ImGui 1.86, which reads
// io.MouseDown once a frame: a press and its release within one frame (a short
// click, 20 ms) would never be seen down. Each frame takes at most one change per
// button, as ImGui 1.87's event queue does, so every click lasts a frame at least.

#include <array>
#include <deque>

namespace osteon::studio_app {

class ImGuiInputQueue {
 public:
  static constexpr int kButtons = 5;  // ImGui's io.MouseDown
  void push(int button, bool down) {
    if (button >= 0 && button < kButtons) changes_[static_cast<size_t>(button)].push_back(down);
  }
  // The buttons' states for the next frame: each button's oldest change applied.
  void nextFrame(bool (&down)[kButtons]) {
    for (size_t b = 0; b < changes_.size(); ++b) {
      if (changes_[b].empty()) continue;
      down[b] = changes_[b].front();
      changes_[b].pop_front();
    }
  }
  bool pending() const {
    for (const auto& c : changes_)
      if (!c.empty()) return true;
    return false;
  }

 private:
  std::array<std::deque<bool>, kButtons> changes_;
};

}  // namespace osteon::studio_app
