#pragma once
// Where a window keeps the user's work (the studio's session, labels and seeds; the
// viewer's placements): the folder the user gives (`--out DIR`); else the folder
// beside the input; else, when that folder cannot be written (a read-only share, a
// DVD, a shared data folder), a folder of the user's own data —
// $XDG_DATA_HOME/osteon/NAME-HASH (~/.local/share when unset), the hash of the
// input's place telling apart inputs of one name — with a notice saying where.

#include <filesystem>
#include <string>

#include "common/Expected.h"

namespace osteon {

struct WorkFolder {
  std::filesystem::path folder;
  std::string notice;  // why the work is not beside the input, and where it goes; "" beside it or in --out
};

// `beside`: the folder the work would be in; `name`: the input's name, for the data
// folder's; `what`: the notice's subject ("the placements are"). A --out folder is
// made when missing; one that cannot be made or written is an error naming it.
Expected<WorkFolder> chooseWorkFolder(const std::filesystem::path& beside, const std::string& name,
                                      const std::filesystem::path& out_dir, const std::string& what);

// `folder` made when missing and checked writable. The error says why, without the
// folder: kCannotBeMade and the system's reason, or "cannot be written".
inline const std::string kCannotBeMade = "cannot be made: ";
Status makeWritableFolder(const std::filesystem::path& folder);

// Whether a file can be made in `folder` (tried: a read-only mount, permissions, a full disk).
bool folderWritable(const std::filesystem::path& folder);

// $XDG_DATA_HOME/osteon, or $HOME/.local/share/osteon.
std::filesystem::path userDataFolder();

}  // namespace osteon
