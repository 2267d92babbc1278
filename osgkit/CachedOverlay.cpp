#include "osgkit/CachedOverlay.h"

#include <algorithm>

#include <osg/BlendFunc>

namespace osteon::osgkit {
namespace {

// Traverses into the texture's camera only when the drawables changed: a camera
// culled every frame would clear and redraw the texture every frame.
class CullWhenDirty : public osg::NodeCallback {
 public:
  explicit CullWhenDirty(std::shared_ptr<std::atomic<bool>> dirty) : dirty_(std::move(dirty)) {}
  void operator()(osg::Node* node, osg::NodeVisitor* visitor) override {
    if (dirty_->exchange(false)) traverse(node, visitor);
  }

 private:
  std::shared_ptr<std::atomic<bool>> dirty_;
};

}  // namespace

CachedOverlay::CachedOverlay()
    : root_(new osg::Group),
      camera_(new osg::Camera),
      content_(new osg::Geode),
      texture_(new osg::Texture2D),
      quad_(new osg::Geometry) {
  texture_->setInternalFormat(GL_RGBA8);
  texture_->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);  // texel for pixel: crisp text
  texture_->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture_->setResizeNonPowerOfTwoHint(false);

  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::PRE_RENDER);
  camera_->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  camera_->setClearColor(osg::Vec4(0, 0, 0, 0));
  camera_->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setAllowEventFocus(false);
  camera_->attach(osg::Camera::COLOR_BUFFER, texture_.get());
  // Colour premultiplied by its alpha, and the alpha itself accumulated, so that
  // the rectangle composites as the drawables would have blended onto the window.
  camera_->getOrCreateStateSet()->setAttributeAndModes(
      new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA),
      osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  camera_->addChild(content_);
  osg::ref_ptr<osg::Group> when_dirty = new osg::Group;
  when_dirty->setCullCallback(new CullWhenDirty(dirty_));
  when_dirty->setCullingActive(false);
  when_dirty->addChild(camera_);

  quad_->setVertexArray(new osg::Vec3Array(4));
  quad_->setTexCoordArray(0, new osg::Vec2Array(4));
  auto white = new osg::Vec4Array(1);
  (*white)[0] = osg::Vec4(1, 1, 1, 1);
  quad_->setColorArray(white, osg::Array::BIND_OVERALL);
  quad_->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  quad_->setDataVariance(osg::Object::DYNAMIC);
  quad_->setUseDisplayList(false);
  osg::StateSet* state = quad_->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture_.get());
  state->setAttributeAndModes(new osg::BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setRenderBinDetails(-1, "RenderBin");  // before the overlay's other text
  osg::ref_ptr<osg::Geode> shown = new osg::Geode;
  shown->addDrawable(quad_);

  root_->addChild(when_dirty);
  root_->addChild(shown);
  resize(width_, height_);
}

void CachedOverlay::addDrawable(osg::Drawable* drawable) {
  content_->addDrawable(drawable);
  redraw();
}

void CachedOverlay::resize(int width, int height) {
  redraw();
  if (std::max(width, 1) == width_ && std::max(height, 1) == height_ && texture_->getTextureWidth() > 0) return;
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  camera_->resizeAttachments(width_, height_);  // the texture too, and its framebuffer made anew
  camera_->setViewport(0, 0, width_, height_);
  camera_->setProjectionMatrixAsOrtho2D(0, width_, 0, height_);
}

void CachedOverlay::setShownArea(float x0, float y0, float x1, float y1) {
  auto& corners = static_cast<osg::Vec3Array&>(*quad_->getVertexArray());
  auto& texels = static_cast<osg::Vec2Array&>(*quad_->getTexCoordArray(0));
  const float xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
  for (int i = 0; i < 4; ++i) {
    corners[i].set(xs[i], ys[i], 0);
    texels[i].set(xs[i] / static_cast<float>(width_), ys[i] / static_cast<float>(height_));
  }
  corners.dirty();
  texels.dirty();
  quad_->dirtyBound();
}

void CachedOverlay::setVisible(bool visible) {
  root_->setNodeMask(visible ? ~0u : 0u);
  if (visible) redraw();
}

}  // namespace osteon::osgkit
