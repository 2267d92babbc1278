#include "WorkPlace.h"

#include "common/WorkFolder.h"

namespace osteon::studio_app {

StudioFiles studioFilesIn(const std::filesystem::path& folder, const std::filesystem::path& input) {
  const StudioFiles beside = studioFilesBeside(input);
  return {folder / beside.labels.filename(), folder / beside.seeds.filename(), folder / beside.session.filename()};
}

Expected<WorkPlace> chooseWorkPlace(const std::filesystem::path& input, const std::filesystem::path& out_dir) {
  const StudioFiles beside = studioFilesBeside(input);
  auto folder = chooseWorkFolder(beside.session.parent_path(), beside.session.stem().stem().string(), out_dir,
                                 "the session, labels and seeds are");
  if (!folder) return folder.error();
  return WorkPlace{studioFilesIn(folder->folder, input), folder->notice};
}

}  // namespace osteon::studio_app
