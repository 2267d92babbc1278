#pragma once
// The studio's window as 3D Slicer's four-up layout shows a scan: axial top
// left, the 3D view top right (bones and the three slice planes in place),
// sagittal bottom left, coronal bottom right. For now it draws once and writes
// the window to an image (the script's `screenshot`); the interactive window
// (mouse, brushes, panels) comes next on the same layout.

#include <filesystem>

#include "StudioView.h"
#include "common/Expected.h"

namespace osteon::studio_app {

// Renders the session as the view shows it into a width × height window and
// writes it (PNG, through a temporary file). Needs an X display (xvfb-run).
Status writeStudioScreenshot(const studio::StudioSession& session, const StudioView& view,
                             const std::filesystem::path& path, int width = 1280, int height = 960);

}  // namespace osteon::studio_app
