#pragma once
// Overlay drawables that change seldom (the help), drawn into a texture only when
// they change and shown each frame as one textured rectangle. Under Mesa's
// llvmpipe the help's ~1500 outlined glyphs took 45 ms a frame to draw (4 knee
// bones took 14 ms); the rectangle takes about one.

#include <atomic>
#include <memory>

#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Texture2D>

namespace osteon::osgkit {

class CachedOverlay {
 public:
  CachedOverlay();

  // Drawn in window pixels, as the overlay camera draws (origin bottom left).
  void addDrawable(osg::Drawable* drawable);
  // The window's size: the cache is redrawn at it.
  void resize(int width, int height);
  // The part of the window the cache shows (its drawables' extent), in window pixels.
  void setShownArea(float x0, float y0, float x1, float y1);
  // The drawables changed: drawn again on the next frame that shows them.
  void redraw() { dirty_->store(true); }
  void setVisible(bool visible);

  osg::Node* node() const { return root_.get(); }  // under the overlay camera

 private:
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Camera> camera_;  // renders the drawables into texture_
  osg::ref_ptr<osg::Geode> content_;
  osg::ref_ptr<osg::Texture2D> texture_;
  osg::ref_ptr<osg::Geometry> quad_;
  std::shared_ptr<std::atomic<bool>> dirty_ = std::make_shared<std::atomic<bool>>(true);
  int width_ = 1, height_ = 1;
};

}  // namespace osteon::osgkit
