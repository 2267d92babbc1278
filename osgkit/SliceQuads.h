#pragma once
// Slice images (SliceImages.h) on quads: flat, in a 2D view's pixels, or in place
// in 3D, where the slice lies in the volume (LPS mm). Unlit, both sides shown.

#include <cstdint>

#include <osg/BoundingSphere>
#include <osg/Geode>
#include <osg/Texture2D>

#include "common/Volume.h"
#include "osgkit/SliceImages.h"

namespace osteon::osgkit {

// The volume's centre (LPS mm) and half its diagonal: what a 3D view of its
// slices centres on and keeps in sight.
osg::BoundingSphere volumeBounds(const VolumeGeometry& geometry);

// A texture for slice images that change: nearest-voxel filtering, any size.
osg::ref_ptr<osg::Texture2D> sliceTexture();

// A quad with corners as the image shows them (top left, top right, bottom
// right, bottom left) textured with `texture`.
osg::ref_ptr<osg::Geode> texturedQuad(osg::Texture2D* texture, const osg::Vec3& top_left, const osg::Vec3& top_right,
                                      const osg::Vec3& bottom_right, const osg::Vec3& bottom_left);

// Slice `index` along `axis` in place (LPS mm, voxel edges at its border),
// textured with that slice's image.
osg::ref_ptr<osg::Geode> slicePlane(const VolumeGeometry& geometry, SliceAxis axis, int64_t index,
                                    osg::Texture2D* texture);

}  // namespace osteon::osgkit
