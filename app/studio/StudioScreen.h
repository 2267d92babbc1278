#pragma once
// The studio's four views (StudioScene) drawn once into a window of their own
// and written to an image: the script's `screenshot`.

#include <filesystem>

#include <osg/Vec4>

#include "StudioView.h"
#include "common/Expected.h"

namespace osteon::studio_app {

inline const osg::Vec4 kStudioBackground(0.12f, 0.13f, 0.16f, 1);

// Renders the session as the view shows it into a width × height window and
// writes it (PNG, through a temporary file). Needs an X display (xvfb-run).
Status writeStudioScreenshot(const studio::StudioSession& session, const StudioView& view,
                             const std::filesystem::path& path, int width = 1280, int height = 960);

}  // namespace osteon::studio_app
