#pragma once
// Text for the viewer's labels and overlays.

#include <osg/Vec4>
#include <osgText/Text>

namespace osteon::osgkit {

enum class FontStyle { Proportional, Monospace };

// Screen-sized text (`pixels` high whatever the zoom) in DejaVu Sans (Mono) when
// the font is installed (fonts-dejavu-core), else OSG's built-in font.
osg::ref_ptr<osgText::Text> makeText(float pixels, const osg::Vec4& colour, FontStyle style = FontStyle::Proportional);

}  // namespace osteon::osgkit
