#include "PlacementsSaving.h"

#include "formats/PlacementsFile.h"

namespace osteon::viewer {

Status savePlacements(editing::BoneEditor& editor, const std::filesystem::path& path) {
  Status s = formats::writeSceneFile(editor.sceneContents(), path);
  if (s) editor.markSaved();
  return s;
}

Status loadPlacements(editing::BoneEditor& editor, const std::filesystem::path& path) {
  auto contents = formats::readSceneFile(path);
  if (!contents) return contents.error();
  return editor.applySceneContents(*contents, path.string());
}

}  // namespace osteon::viewer
