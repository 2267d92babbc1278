#pragma once
// The stereo seed view: the studio's session on the display the viewer drives
// (a monitor or a CAVE, in stereo, head-tracked; the display options of
// `osteon view`), life size. The three slice planes stand in 3D where they lie in
// the volume, the seeds around them; the tracked stylus places and validates
// seeds (StylusSeedTool). Keys: PgUp/PgDn the axial plane, Up/Down the coronal,
// Left/Right the sagittal; Tab the next bone for new seeds; Ctrl+Z / Ctrl+Y undo
// and redo; Ctrl+S saves (as the studio's); H the help; Esc back to the studio. The mouse turns the scene (the
// trackball), or, with the desktop tracker, is the stylus (G and N its buttons).

#include <filesystem>
#include <functional>
#include <string>

#include "StudioController.h"
#include "common/Expected.h"
#include "device/DisplayConfig.h"

namespace osteon::studio_app {

struct StereoSeedOptions {
  device::DisplayConfig display;
  // Non-empty: headless. The tracker is played from 0 to replay_s at 60 Hz (its
  // stylus acting on the session as it would live), then every window of the
  // display is written (osgkit::screenshotPath names them) and the view closes.
  std::filesystem::path screenshot;
  double replay_s = 0;
};

// The keys and buttons, as the view's help shows them.
const std::string& stereoSeedHelpText();

// Needs an X display. Returns when Esc is pressed or the window closed, or after
// the screenshot; `info` receives the lines for the user.
Status runStereoSeedView(StudioController& controller, const StereoSeedOptions& options,
                         const std::function<void(const std::string&)>& info);

}  // namespace osteon::studio_app
