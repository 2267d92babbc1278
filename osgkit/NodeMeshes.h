#pragma once
// OpenSceneGraph nodes → core meshes: the triangles of any loaded model (our own
// bone scenes, or STL/OBJ/PLY/.osgb read by osgDB's plugins), in the node's frame,
// with identical positions welded so that neighbouring triangles share vertices.

#include <optional>
#include <string>
#include <vector>

#include <osg/Node>

#include "common/TriangleMesh.h"

namespace osteon::osgkit {

// Every triangle under `node` (strips, fans and quads are split), transformed by
// the MatrixTransforms on the way down, as one mesh named `name`. Its colour is
// the first overall colour or material diffuse found; `found_colour` tells whether
// there was one (else the mesh keeps white).
TriangleMesh meshOfNode(const osg::Node& node, const std::string& name, bool* found_colour = nullptr);

// A bone scene as makeBoneGraph or the .bones plugin makes it: one mesh per child
// of the root group, named as the child.
std::vector<TriangleMesh> meshesOfBoneGraph(const osg::Node& root);

}  // namespace osteon::osgkit
