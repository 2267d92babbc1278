#pragma once
// The studio's four views (StudioScene) drawn once into a window of their own
// and written to an image: the script's `screenshot`.

#include <filesystem>

#include <osg/Image>
#include <osg/Vec4>

#include "StudioScene.h"
#include "StudioView.h"
#include "common/Expected.h"

namespace osteon::studio_app {

inline const osg::Vec4 kStudioBackground(0.12f, 0.13f, 0.16f, 1);

// Draws the scene, laid out for width × height, into a window of its own and
// reads it back (RGB, rows from the bottom). Needs an X display.
Expected<osg::ref_ptr<const osg::Image>> renderStudioScene(StudioScene& scene, int width, int height);

// Renders the session as the view shows it into a width × height window and
// writes it (PNG, through a temporary file). Needs an X display (xvfb-run).
Status writeStudioScreenshot(const studio::StudioSession& session, const StudioView& view,
                             const std::filesystem::path& path, int width = 1280, int height = 960);

}  // namespace osteon::studio_app
