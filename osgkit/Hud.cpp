#include "osgkit/Hud.h"

#include <algorithm>
#include <cstdio>

#include <osg/Geode>

#include "osgkit/InteractiveBoneGraph.h"
#include "osgkit/ViewerFont.h"

namespace osteon::osgkit {
namespace {

constexpr float kMargin = 12;
constexpr float kLine = 18;
const osg::Vec4 kPanelColour(0.05f, 0.06f, 0.08f, 0.72f);
constexpr float kPanelMargin = 8;
constexpr float kHelpSize = 15, kStatusSize = 16, kCaptionSize = 22;  // pixels, on a screen wide enough

// A dark, translucent rectangle, drawn before the text: readable over the bones,
// which still show faintly through it. Its corners follow the help's extent.
osg::ref_ptr<osg::Geometry> makePanel() {
  osg::ref_ptr<osg::Geometry> panel = new osg::Geometry;
  panel->setDataVariance(osg::Object::DYNAMIC);
  panel->setUseDisplayList(false);
  panel->setVertexArray(new osg::Vec3Array(4));
  auto colour = new osg::Vec4Array(1);
  (*colour)[0] = kPanelColour;
  panel->setColorArray(colour, osg::Array::BIND_OVERALL);
  panel->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  osg::StateSet* state = panel->getOrCreateStateSet();
  state->setMode(GL_BLEND, osg::StateAttribute::ON);
  state->setRenderBinDetails(-1, "RenderBin");  // before the text, whatever bin that is in
  return panel;
}

}  // namespace

Hud::Hud(std::vector<std::string> bone_names, const std::string& help_text)
    : names_(std::move(bone_names)), camera_(new osg::Camera) {
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::POST_RENDER);
  camera_->setClearMask(GL_DEPTH_BUFFER_BIT);
  camera_->setAllowEventFocus(false);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setNodeMask(kHudMask);
  camera_->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  camera_->getOrCreateStateSet()->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);

  help_ = makeText(kHelpSize, osg::Vec4(0.9f, 0.9f, 0.9f, 1), FontStyle::Monospace);
  help_->setText(help_text);
  help_->setAlignment(osgText::Text::LEFT_TOP);
  table_ = makeText(kHelpSize, osg::Vec4(1, 1, 1, 1), FontStyle::Monospace);
  table_->setAlignment(osgText::Text::RIGHT_TOP);
  table_->setBackdropType(osgText::Text::OUTLINE);
  help_->setBackdropType(osgText::Text::OUTLINE);
  help_panel_ = makePanel();
  status_ = makeText(kStatusSize, osg::Vec4(0.8f, 0.9f, 1, 1));
  status_->setAlignment(osgText::Text::LEFT_BOTTOM);
  status_->setBackdropType(osgText::Text::OUTLINE);
  tracker_ = makeText(kStatusSize, osg::Vec4(0.8f, 0.9f, 1, 1));
  tracker_->setAlignment(osgText::Text::RIGHT_BOTTOM);
  tracker_->setBackdropType(osgText::Text::OUTLINE);
  caption_ = makeText(kCaptionSize, osg::Vec4(1, 0.95f, 0.7f, 1));
  caption_->setAlignment(osgText::Text::CENTER_BOTTOM);
  caption_->setBackdropType(osgText::Text::OUTLINE);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(help_panel_);
  for (osgText::Text* t : {help_.get(), table_.get(), status_.get(), tracker_.get(), caption_.get()})
    geode->addDrawable(t);
  camera_->addChild(geode);
  resize(1280, 800);
}

void Hud::resize(int width, int height) {
  width_ = width;
  height_ = height;
  camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  // On a narrow screen (a CAVE wall's share of a desktop window) the text shrinks
  // until the help fits across it, to half its size at most.
  help_->setCharacterSize(kHelpSize);
  const float natural = help_->getBoundingBox().xMax() - help_->getBoundingBox().xMin();
  scale_ = std::clamp((width - 2 * kMargin - 2 * kPanelMargin) / std::max(natural, 1.0f), 0.5f, 1.0f);
  help_->setCharacterSize(kHelpSize * scale_);
  table_->setCharacterSize(kHelpSize * scale_);
  status_->setCharacterSize(kStatusSize * scale_);
  tracker_->setCharacterSize(kStatusSize * scale_);
  caption_->setCharacterSize(kCaptionSize * scale_);
  help_->setPosition({kMargin, height - kMargin, 0});
  const osg::BoundingBox box = help_->getBoundingBox();
  auto& corners = static_cast<osg::Vec3Array&>(*help_panel_->getVertexArray());
  const float x0 = box.xMin() - kPanelMargin, x1 = box.xMax() + kPanelMargin;
  const float y0 = box.yMin() - kPanelMargin, y1 = box.yMax() + kPanelMargin;
  corners[0].set(x0, y0, 0);
  corners[1].set(x1, y0, 0);
  corners[2].set(x1, y1, 0);
  corners[3].set(x0, y1, 0);
  corners.dirty();
  help_panel_->dirtyBound();
  help_right_ = x1;
  help_bottom_ = y0;
  placeTable();
  status_->setPosition({kMargin, kMargin, 0});
  tracker_->setPosition({width - kMargin, kMargin, 0});
  caption_->setPosition({width / 2.0f, kMargin + 2 * kLine * scale_, 0});
}

void Hud::placeTable() {
  // Right of the help, or under it where both do not fit side by side.
  const float table_width = table_->getBoundingBox().xMax() - table_->getBoundingBox().xMin();
  const bool beside = !help_visible_ || help_right_ + kMargin + table_width <= width_ - kMargin;
  table_->setPosition({width_ - kMargin, beside ? height_ - kMargin : help_bottom_ - kMargin, 0});
}

void Hud::setHelpText(const std::string& text) {
  help_->setText(text, osgText::String::ENCODING_UTF8);
  resize(width_, height_);  // the backdrop follows the text's extent
}

void Hud::setTableVisible(bool visible) { table_->setNodeMask(visible ? ~0u : 0u); }

void Hud::showCaption(const std::string& caption) {
  caption_text_ = caption;
  caption_->setText(caption, osgText::String::ENCODING_UTF8);
}

void Hud::setHelpVisible(bool visible) {
  help_visible_ = visible;
  help_->setNodeMask(visible ? ~0u : 0u);
  help_panel_->setNodeMask(visible ? ~0u : 0u);
  resize(width_, height_);  // the table moves up when the help goes
}

std::string Hud::distanceTable(const collision::ProximityReport& report, const std::vector<std::string>& names) {
  // Every row as wide as the widest, in a monospace font: the overlay right-aligns
  // each line, so equal widths keep the pair and value columns straight.
  std::vector<std::pair<std::string, std::string>> rows;
  size_t pair_width = 0, value_width = 0;
  for (const collision::PairProximity& p : report.pairs) {
    std::string value;
    char number[64];
    if (p.overlapping()) {
      std::snprintf(number, sizeof number, "%s %.2f mm deep, %.3f mL", p.intersecting ? "overlap" : "inside",
                    p.penetration_mm, p.overlap_ml);
      value = number;
      if (p.intersecting) value += ", " + std::to_string(p.overlapping_triangles.size()) + " triangle pairs";
    } else {
      std::snprintf(number, sizeof number, "%.2f mm", p.distance_mm);
      value = number;
    }
    rows.emplace_back(names[p.a] + " - " + names[p.b], value);
    pair_width = std::max(pair_width, rows.back().first.size());
    value_width = std::max(value_width, rows.back().second.size());
  }
  std::string table;
  for (const auto& [pair, value] : rows)
    table += pair + std::string(pair_width - pair.size() + 2, ' ') + std::string(value_width - value.size(), ' ') +
             value + "\n";
  return table;
}

void Hud::showDistances(const collision::TimedReport& timed) {
  char footer[120];
  std::snprintf(footer, sizeof footer, "proximity %.2f ms, %lld of %zu pairs recomputed", timed.seconds * 1e3,
                static_cast<long long>(timed.report.pairs_computed), timed.report.pairs.size());
  table_->setText(distanceTable(timed.report, names_) + footer);
  placeTable();
}

void Hud::showStatus(const std::string& status) {
  status_text_ = status;
  status_->setText(status);
}

void Hud::showTracker(const std::string& line) {
  tracker_->setText(line);
  // Lost, unseen glasses and refused poses are what the user must notice.
  const bool trouble = line.find("LOST") != std::string::npos || line.find("no head body") != std::string::npos ||
                       line.find("refused") != std::string::npos;
  tracker_->setColor(trouble ? osg::Vec4(1, 0.6f, 0.2f, 1) : osg::Vec4(0.8f, 0.9f, 1, 1));
}

}  // namespace osteon::osgkit
