#include "osgkit/ScreenCapture.h"

#include <osgDB/WriteFile>

#include "common/AtomicFile.h"

namespace osteon::osgkit {

void ScreenCapture::operator()(osg::RenderInfo& info) const {
  if (!armed_) return;
  armed_ = false;
  // The whole window: its other screens' cameras have drawn by now.
  const osg::GraphicsContext::Traits* window = info.getState()->getGraphicsContext()->getTraits();
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->readPixels(0, 0, window->width, window->height, GL_RGB, GL_UNSIGNED_BYTE);
  image_ = image;
}

Status writeImage(const osg::Image& image, const std::filesystem::path& path) {
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  if (!osgDB::writeImageFile(image, output.tempPath().string()))
    return badInput(path.string() + ": OpenSceneGraph could not write an image in this format");
  return output.commit();
}

}  // namespace osteon::osgkit
