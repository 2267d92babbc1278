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
constexpr int kFirstTextBin = 10;  // the changing texts' bins, after the cached help (bin 0)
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
  state->setRenderBinDetails(-1, "RenderBin");  // before the text it backs (the overlay's own bins set it later)
  return panel;
}

// The panel around the text's extent (nothing where the text is empty or hidden).
// Returns the panel's corners: x0, y0, x1, y1.
osg::Vec4 fitPanel(osg::Geometry& panel, const osgText::Text& text) {
  const osg::BoundingBox box = text.getBoundingBox();
  const bool shown = text.getNodeMask() != 0 && !text.getText().empty() && box.valid();
  const float x0 = shown ? box.xMin() - kPanelMargin : 0, x1 = shown ? box.xMax() + kPanelMargin : 0;
  const float y0 = shown ? box.yMin() - kPanelMargin : 0, y1 = shown ? box.yMax() + kPanelMargin : 0;
  auto& corners = static_cast<osg::Vec3Array&>(*panel.getVertexArray());
  corners[0].set(x0, y0, 0);
  corners[1].set(x1, y0, 0);
  corners[2].set(x1, y1, 0);
  corners[3].set(x0, y1, 0);
  corners.dirty();
  panel.dirtyBound();
  return {x0, y0, x1, y1};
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
  help_->setBackdropType(osgText::Text::OUTLINE);  // drawn once into the cache: its cost does not matter
  help_panel_ = makePanel();
  status_ = makeText(kStatusSize, osg::Vec4(0.8f, 0.9f, 1, 1));
  status_->setAlignment(osgText::Text::LEFT_BOTTOM);
  tracker_ = makeText(kStatusSize, osg::Vec4(0.8f, 0.9f, 1, 1));
  tracker_->setAlignment(osgText::Text::RIGHT_BOTTOM);
  caption_ = makeText(kCaptionSize, osg::Vec4(1, 0.95f, 0.7f, 1));
  caption_->setAlignment(osgText::Text::CENTER_BOTTOM);
  help_cache_.addDrawable(help_panel_);
  help_cache_.addDrawable(help_);
  camera_->addChild(help_cache_.node());
  // The text that changes as bones move sits on panels too, not outlined: the
  // outline's shader samples each glyph ten times, and under llvmpipe that took
  // 10 of a 28 ms frame for a 7-row table and the status line.
  // Each text is drawn right after its own panel, the status line (which carries
  // the prompts: "unsaved moves: …") last, so where a long table reaches down to
  // it, its panel covers the table and it reads on top. Each drawable has a geode
  // whose bin overrides its own (osgText gives its text a bin of its own choosing).
  int bin = kFirstTextBin;
  auto inItsOwnBin = [&](osg::Drawable* drawable) {
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setCullingActive(false);  // a screen-sized text's bound is not known before it is drawn
    geode->addDrawable(drawable);
    geode->getOrCreateStateSet()->setRenderBinDetails(bin++, "RenderBin", osg::StateSet::OVERRIDE_RENDERBIN_DETAILS);
    camera_->addChild(geode);
  };
  for (osgText::Text* t : {table_.get(), tracker_.get(), caption_.get(), status_.get()}) {
    panels_.emplace_back(t, makePanel());
    inItsOwnBin(panels_.back().second);
    inItsOwnBin(t);
  }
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
  const osg::Vec4 panel = fitPanel(*help_panel_, *help_);
  help_cache_.resize(width, height);
  help_cache_.setShownArea(panel[0], panel[1], panel[2], panel[3]);
  help_right_ = panel[2];
  help_bottom_ = panel[1];
  status_->setPosition({kMargin, kMargin, 0});
  tracker_->setPosition({width - kMargin, kMargin, 0});
  caption_->setPosition({width / 2.0f, kMargin + 2 * kLine * scale_, 0});
  placeTable();
  fitPanels();  // the texts moved
}

void Hud::fitPanels() {
  for (auto& [text, panel] : panels_) fitPanel(*panel, *text);
}

void Hud::fitPanelOf(const osgText::Text& text) {
  for (auto& [t, panel] : panels_)
    if (t == &text) fitPanel(*panel, text);
}

void Hud::placeTable() {
  // Right of the help, or under it where both do not fit side by side.
  const float table_width = table_->getBoundingBox().xMax() - table_->getBoundingBox().xMin();
  const bool beside = !help_visible_ || help_right_ + kMargin + table_width <= width_ - kMargin;
  table_->setPosition({width_ - kMargin, beside ? height_ - kMargin : help_bottom_ - kMargin, 0});
  fitPanelOf(*table_);
}

void Hud::setHelpText(const std::string& text) {
  help_->setText(text, osgText::String::ENCODING_UTF8);
  resize(width_, height_);  // the backdrop follows the text's extent
}

void Hud::setTableVisible(bool visible) {
  table_->setNodeMask(visible ? ~0u : 0u);
  fitPanelOf(*table_);
}

void Hud::showCaption(const std::string& caption) {
  caption_text_ = caption;
  caption_->setText(caption, osgText::String::ENCODING_UTF8);
  fitPanelOf(*caption_);
}

void Hud::setHelpVisible(bool visible) {
  help_visible_ = visible;
  help_cache_.setVisible(visible);
  resize(width_, height_);  // the table moves up when the help goes
}

namespace {

// The pairs in the table's order: as the report has them, or, with more than
// `max_rows`, the overlapping ones (deepest first) and then the nearest, sorted as
// far as the first one left out.
std::vector<const collision::PairProximity*> tableOrder(const collision::ProximityReport& report, size_t max_rows) {
  std::vector<const collision::PairProximity*> order;
  for (const collision::PairProximity& p : report.pairs) order.push_back(&p);
  if (max_rows == 0 || order.size() <= max_rows) return order;
  auto nearer = [](const collision::PairProximity* x, const collision::PairProximity* y) {
    if (x->overlapping() != y->overlapping()) return x->overlapping();
    if (x->overlapping()) return x->penetration_mm > y->penetration_mm;
    return x->distance_mm < y->distance_mm;
  };
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(max_rows + 1), order.end(), nearer);
  return order;
}

std::string pairValue(const collision::PairProximity& p) {
  char number[64];
  if (!p.overlapping()) {
    std::snprintf(number, sizeof number, "%.2f mm", p.distance_mm);
    return number;
  }
  std::snprintf(number, sizeof number, "%s %.2f mm deep, %.3f mL", p.intersecting ? "overlap" : "inside",
                p.penetration_mm, p.overlap_ml);
  std::string value = number;
  if (p.intersecting) value += ", " + std::to_string(p.overlapping_triangles.size()) + " triangle pairs";
  return value;
}

}  // namespace

std::string Hud::distanceTable(const collision::ProximityReport& report, const std::vector<std::string>& names,
                               size_t max_rows) {
  // Every row as wide as the widest, in a monospace font: the overlay right-aligns
  // each line, so equal widths keep the pair and value columns straight.
  const std::vector<const collision::PairProximity*> ordered = tableOrder(report, max_rows);
  const size_t shown = max_rows == 0 ? ordered.size() : std::min(max_rows, ordered.size());
  std::vector<std::pair<std::string, std::string>> rows;
  size_t pair_width = 0, value_width = 0;
  for (size_t r = 0; r < shown; ++r) {
    const collision::PairProximity* p = ordered[r];
    rows.emplace_back(names[p->a] + " - " + names[p->b], pairValue(*p));
    pair_width = std::max(pair_width, rows.back().first.size());
    value_width = std::max(value_width, rows.back().second.size());
  }
  std::string table;
  for (const auto& [pair, value] : rows)
    table += pair + std::string(pair_width - pair.size() + 2, ' ') + std::string(value_width - value.size(), ' ') +
             value + "\n";
  if (shown < ordered.size()) {
    char more[96];
    const collision::PairProximity& nearest_left_out = *ordered[shown];
    if (nearest_left_out.overlapping())
      std::snprintf(more, sizeof more, "and %zu more pairs, some overlapping\n", ordered.size() - shown);
    else
      std::snprintf(more, sizeof more, "and %zu more pairs, %.2f mm or more apart\n", ordered.size() - shown,
                    nearest_left_out.distance_mm);
    table += more;
  }
  return table;
}

void Hud::showDistances(const collision::TimedReport& timed) {
  char footer[120];
  std::snprintf(footer, sizeof footer, "proximity %.2f ms, %lld of %zu pairs recomputed", timed.seconds * 1e3,
                static_cast<long long>(timed.report.pairs_computed), timed.report.pairs.size());
  table_->setText(distanceTable(timed.report, names_, table_rows_) + footer);
  placeTable();
}

void Hud::showStatus(const std::string& status) {
  status_text_ = status;
  status_->setText(status);
  fitPanelOf(*status_);
}

void Hud::showTracker(const std::string& line) {
  tracker_->setText(line);
  // Lost, unseen glasses and refused poses are what the user must notice.
  const bool trouble = line.find("LOST") != std::string::npos || line.find("no head body") != std::string::npos ||
                       line.find("refused") != std::string::npos;
  tracker_->setColor(trouble ? osg::Vec4(1, 0.6f, 0.2f, 1) : osg::Vec4(0.8f, 0.9f, 1, 1));
  fitPanelOf(*tracker_);
}

}  // namespace osteon::osgkit
