#pragma once
// The on-screen overlay: help (keys and mouse), the table of pairwise distances,
// and a status line. Drawn by its own orthographic camera, one unit per pixel.

#include <optional>
#include <string>
#include <vector>

#include <osg/Camera>
#include <osg/Geometry>
#include <osgText/Text>

#include "collision/ProximityWorker.h"
#include "osgkit/CachedOverlay.h"

namespace osteon::osgkit {

class Hud {
 public:
  static constexpr size_t kDefaultTableRows = 12;

  // `help_text`: the help panel's (the viewer's: viewer::viewerHelpText()).
  Hud(std::vector<std::string> bone_names, const std::string& help_text);

  osg::Camera* camera() const { return camera_.get(); }
  void resize(int width, int height);
  void setHelpVisible(bool visible);
  // Whether the help fits across the screen at its full size (else it is shrunk).
  bool helpFits() const { return scale_ >= 1; }
  bool helpVisible() const { return help_visible_; }
  // The help panel's text (a scene shows its step list there).
  void setHelpText(const std::string& text);
  void setTableVisible(bool visible);
  // A line or two for the viewer, large, centred above the status line ("": none).
  void showCaption(const std::string& caption);
  const std::string& captionText() const { return caption_text_; }

  void showDistances(const collision::TimedReport& report);
  void showStatus(const std::string& status);
  const std::string& statusText() const { return status_text_; }
  // The tracker's line (bottom right): what it is, connected or LOST, packets.
  void showTracker(const std::string& line);

  // At most this many pairs in the overlay's table (0: every pair); beyond it the
  // nearest are shown (overlapping ones first) and a line counts the rest.
  void setTableRows(size_t rows) { table_rows_ = rows; }

  // The table as text, one line per pair (also printed by `osteon view --screenshot`).
  // With more pairs than `max_rows` (> 0): the overlapping pairs, deepest first,
  // then the nearest, `max_rows` in all, and a last line for the pairs left out.
  static std::string distanceTable(const collision::ProximityReport& report, const std::vector<std::string>& names,
                                   size_t max_rows = 0);

 private:
  void placeTable();
  void fitPanels();                            // each changing text's panel to its extent
  void fitPanelOf(const osgText::Text& text);  // that text's only (it changed)

  std::vector<std::string> names_;
  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osgText::Text> help_, table_, status_, tracker_, caption_;
  osg::ref_ptr<osg::Geometry> help_panel_;  // the dark backdrop behind the help
  CachedOverlay help_cache_;                // the help and its panel, drawn only when they change
  std::vector<std::pair<osgText::Text*, osg::ref_ptr<osg::Geometry>>> panels_;  // table, status, tracker, caption
  std::string status_text_, caption_text_;
  bool help_visible_ = true;
  size_t table_rows_ = kDefaultTableRows;
  float scale_ = 1;  // of the text, to fit a narrow screen
  float help_right_ = 0, help_bottom_ = 0;
  int width_ = 1, height_ = 1;
};

}  // namespace osteon::osgkit
