#include "osgkit/Hud.h"

#include <cstdio>

#include <osg/Geode>

#include "osgkit/InteractiveBoneGraph.h"
#include "osgkit/ViewerFont.h"

namespace osteon::osgkit {
namespace {

constexpr float kMargin = 12;
constexpr float kLine = 18;

}  // namespace

const std::string& viewerHelpText() {
  static const std::string text =
      "Mouse\n"
      "  left click          select the bone under the cursor (background: none)\n"
      "  left drag           turn the camera      middle: pan      right / wheel: zoom\n"
      "  Ctrl + left drag    move the selected bone in the screen plane\n"
      "  Shift + left drag   rotate the selected bone about its centre\n"
      "  Ctrl + right drag   move the selected bone towards / away from you\n"
      "Keys\n"
      "  Tab                 select the next bone\n"
      "  arrows, PgUp/PgDn   nudge the selected bone 1 mm (Shift: 0.1 mm)\n"
      "  [ ]                 rotate it 1 degree about the view axis (Shift: 0.1)\n"
      "  Ctrl+Z / Ctrl+Y     undo / redo\n"
      "  r / R               reset the selected bone / all bones\n"
      "  Ctrl+S / Ctrl+L     save / load the scene file (bone transforms)\n"
      "  G (hold) / N        the stylus (--tracker desktop: the mouse): grab / next bone\n"
      "  Space               home camera     h  this help     Esc  quit";
  return text;
}

Hud::Hud(std::vector<std::string> bone_names) : names_(std::move(bone_names)), camera_(new osg::Camera) {
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::POST_RENDER);
  camera_->setClearMask(GL_DEPTH_BUFFER_BIT);
  camera_->setAllowEventFocus(false);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setNodeMask(kHudMask);
  camera_->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  camera_->getOrCreateStateSet()->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);

  help_ = makeText(15, osg::Vec4(0.9f, 0.9f, 0.9f, 1), FontStyle::Monospace);
  help_->setText(viewerHelpText());
  help_->setAlignment(osgText::Text::LEFT_TOP);
  help_->setBackdropType(osgText::Text::OUTLINE);
  table_ = makeText(15, osg::Vec4(1, 1, 1, 1), FontStyle::Monospace);
  table_->setAlignment(osgText::Text::RIGHT_TOP);
  table_->setBackdropType(osgText::Text::OUTLINE);
  status_ = makeText(16, osg::Vec4(0.8f, 0.9f, 1, 1));
  status_->setAlignment(osgText::Text::LEFT_BOTTOM);
  status_->setBackdropType(osgText::Text::OUTLINE);
  tracker_ = makeText(16, osg::Vec4(0.8f, 0.9f, 1, 1));
  tracker_->setAlignment(osgText::Text::RIGHT_BOTTOM);
  tracker_->setBackdropType(osgText::Text::OUTLINE);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  for (osgText::Text* t : {help_.get(), table_.get(), status_.get(), tracker_.get()}) geode->addDrawable(t);
  camera_->addChild(geode);
  resize(1280, 800);
}

void Hud::resize(int width, int height) {
  width_ = width;
  height_ = height;
  camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  help_->setPosition({kMargin, height - kMargin, 0});
  table_->setPosition({width - kMargin, height - kMargin, 0});
  status_->setPosition({kMargin, kMargin, 0});
  tracker_->setPosition({width - kMargin, kMargin, 0});
}

void Hud::setHelpVisible(bool visible) {
  help_visible_ = visible;
  help_->setNodeMask(visible ? ~0u : 0u);
}

std::string Hud::distanceTable(const collision::ProximityReport& report, const std::vector<std::string>& names) {
  std::string table;
  char line[200];
  for (const collision::PairProximity& p : report.pairs) {
    const std::string pair = names[p.a] + " - " + names[p.b];
    if (p.intersecting)
      std::snprintf(line, sizeof line, "%-24s overlap, %zu triangle pairs\n", pair.c_str(),
                    p.overlapping_triangles.size());
    else if (p.inside)
      std::snprintf(line, sizeof line, "%-24s inside\n", pair.c_str());
    else
      std::snprintf(line, sizeof line, "%-24s %8.2f mm\n", pair.c_str(), p.distance_mm);
    table += line;
  }
  return table;
}

void Hud::showDistances(const collision::TimedReport& timed) {
  char footer[120];
  std::snprintf(footer, sizeof footer, "proximity %.2f ms, %lld of %zu pairs recomputed", timed.seconds * 1e3,
                static_cast<long long>(timed.report.pairs_computed), timed.report.pairs.size());
  table_->setText(distanceTable(timed.report, names_) + footer);
}

void Hud::showStatus(const std::string& status) {
  status_text_ = status;
  status_->setText(status);
}

void Hud::showTracker(const std::string& line) {
  tracker_->setText(line);
  // Lost is the one state the user must notice.
  tracker_->setColor(line.find("LOST") != std::string::npos ? osg::Vec4(1, 0.6f, 0.2f, 1)
                                                            : osg::Vec4(0.8f, 0.9f, 1, 1));
}

}  // namespace osteon::osgkit
