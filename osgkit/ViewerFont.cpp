#include "osgkit/ViewerFont.h"

#include <filesystem>

#include <osgText/Font>

namespace osteon::osgkit {
namespace {

osg::ref_ptr<osgText::Font> loadFont(const char* path) {
  osg::ref_ptr<osgText::Font> f;
  if (std::filesystem::exists(path)) f = osgText::readRefFontFile(path);
  return f ? f : osgText::Font::getDefaultFont();
}

osg::ref_ptr<osgText::Font> viewerFont(FontStyle style) {
  static osg::ref_ptr<osgText::Font> proportional = loadFont("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  static osg::ref_ptr<osgText::Font> monospace = loadFont("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf");
  return style == FontStyle::Monospace ? monospace : proportional;
}

}  // namespace

osg::ref_ptr<osgText::Text> makeText(float pixels, const osg::Vec4& colour, FontStyle style) {
  osg::ref_ptr<osgText::Text> text = new osgText::Text;
  text->setFont(viewerFont(style));
  text->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
  text->setCharacterSize(pixels);
  text->setColor(colour);
  text->setDataVariance(osg::Object::DYNAMIC);
  return text;
}

}  // namespace osteon::osgkit
