#include "osgkit/SliceQuads.h"

#include <cmath>

#include <osg/Geometry>

namespace osteon::osgkit {

osg::BoundingSphere volumeBounds(const VolumeGeometry& g) {
  const Vec3 centre = g.indexToLps({(g.size[0] - 1) / 2.0, (g.size[1] - 1) / 2.0, (g.size[2] - 1) / 2.0});
  const double radius =
      0.5 * std::sqrt(std::pow(g.size[0] * g.spacing_mm[0], 2) + std::pow(g.size[1] * g.spacing_mm[1], 2) +
                      std::pow(g.size[2] * g.spacing_mm[2], 2));
  return {osg::Vec3(static_cast<float>(centre[0]), static_cast<float>(centre[1]), static_cast<float>(centre[2])),
          static_cast<float>(radius)};
}

osg::ref_ptr<osg::Texture2D> sliceTexture() {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D;
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setResizeNonPowerOfTwoHint(false);
  texture->setDataVariance(osg::Object::DYNAMIC);
  return texture;
}

osg::ref_ptr<osg::Geode> texturedQuad(osg::Texture2D* texture, const osg::Vec3& top_left, const osg::Vec3& top_right,
                                      const osg::Vec3& bottom_right, const osg::Vec3& bottom_left) {
  osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
  auto corners = new osg::Vec3Array;
  for (const osg::Vec3& v : {bottom_left, bottom_right, top_right, top_left}) corners->push_back(v);
  auto uv = new osg::Vec2Array;
  for (const osg::Vec2& t : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)}) uv->push_back(t);
  quad->setVertexArray(corners);
  quad->setTexCoordArray(0, uv);
  auto white = new osg::Vec4Array(1);
  (*white)[0].set(1, 1, 1, 1);
  quad->setColorArray(white, osg::Array::BIND_OVERALL);
  quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  osg::StateSet* state = quad->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture);
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad);
  return geode;
}

osg::ref_ptr<osg::Geode> slicePlane(const VolumeGeometry& g, SliceAxis axis, int64_t index, osg::Texture2D* texture) {
  const double nx = g.size[0] - 0.5, ny = g.size[1] - 0.5, nz = g.size[2] - 0.5, s = static_cast<double>(index);
  auto lps = [&](double i, double j, double k) {
    const Vec3 p = g.indexToLps({i, j, k});
    return osg::Vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  };
  switch (axis) {
    case SliceAxis::Axial:
      return texturedQuad(texture, lps(-0.5, -0.5, s), lps(nx, -0.5, s), lps(nx, ny, s), lps(-0.5, ny, s));
    case SliceAxis::Coronal:
      return texturedQuad(texture, lps(-0.5, s, nz), lps(nx, s, nz), lps(nx, s, -0.5), lps(-0.5, s, -0.5));
    case SliceAxis::Sagittal:
      return texturedQuad(texture, lps(s, -0.5, nz), lps(s, ny, nz), lps(s, ny, -0.5), lps(s, -0.5, -0.5));
  }
  return nullptr;
}

}  // namespace osteon::osgkit
