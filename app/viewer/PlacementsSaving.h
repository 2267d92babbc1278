#pragma once
// Saving and loading an editor's placements and measurements as a scene file
// (.scene.json, formats/PlacementsFile.h): the file I/O the editing model leaves
// to its users (the viewer's Ctrl+S and Ctrl+L, its autosave, scene runs).

#include <filesystem>

#include "common/Expected.h"
#include "editing/BoneEditor.h"

namespace osteon::viewer {

// Through a temporary file; on success the editor's state counts as saved.
Status savePlacements(editing::BoneEditor& editor, const std::filesystem::path& path);

// One undo step; a bad file (unreadable, or naming a bone not in the scene)
// changes nothing, its error naming the file.
Status loadPlacements(editing::BoneEditor& editor, const std::filesystem::path& path);

}  // namespace osteon::viewer
