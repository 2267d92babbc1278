#pragma once
// Each studio action's handler, one per row of formats::studioActionRows(): what
// the session does for it. A friend of StudioSession, so that a handler is a
// short function beside its row's kind instead of a case of one long switch.

#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Progress.h"
#include "formats/StudioScript.h"

namespace osteon::studio {

class StudioSession;

struct SessionActions {
  using Handler = Expected<std::string> (*)(StudioSession&, const formats::StudioAction&, const ProgressFn&);
  // The handler of the action's kind; the view's actions are refused (they are the window's).
  static Expected<std::string> run(StudioSession& session, const formats::StudioAction& action,
                                   const ProgressFn& progress);
  // Whether the kind has a handler (every row but the view's has one; tested).
  static bool handles(formats::StudioActionKind kind);

 private:
  struct Row {
    formats::StudioActionKind kind;
    Handler run;
  };
  static const std::vector<Row>& rows();
  static std::vector<Row> seedActions();
  static std::vector<Row> seedEdits();
  static std::vector<Row> labelActions();
  static std::vector<Row> historyAndSaves();
};

}  // namespace osteon::studio
