#pragma once
// Reads back a window, after the last of its cameras has drawn, for --screenshot.

#include <filesystem>

#include <osg/Camera>
#include <osg/Image>

#include "common/Expected.h"

namespace osteon::osgkit {

class ScreenCapture : public osg::Camera::DrawCallback {
 public:
  // The next frame the camera draws, the whole window is read back.
  void arm() { armed_ = true; }
  bool captured() const { return image_.valid(); }
  const osg::Image* image() const { return image_.get(); }

  void operator()(osg::RenderInfo& info) const override;

 private:
  mutable bool armed_ = false;
  mutable osg::ref_ptr<osg::Image> image_;
};

// Writes an image (.png, or any format osgDB writes), through a temporary file.
Status writeImage(const osg::Image& image, const std::filesystem::path& path);

}  // namespace osteon::osgkit
