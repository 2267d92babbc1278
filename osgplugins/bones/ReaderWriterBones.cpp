// The .bones pseudo-loader: `osgviewer knee.seg.nrrd.bones` shows the bones of a
// label volume, `osgconv knee.seg.nrrd.bones knee.osgb` converts them. The real
// file is the name without ".bones"; options come through -O (docs/reconstruction.md).

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include "BoneOptions.h"
#include "io/LabelVolumeIO.h"
#include "osgkit/BoneGraph.h"

namespace {

class ReaderWriterBones : public osgDB::ReaderWriter {
 public:
  ReaderWriterBones() {
    supportsExtension("bones", "Osteon: bone meshes of a label volume (.seg.nrrd, .nii.gz) — pseudo-loader");
    for (const auto& [option, help] : osteon::bonesplugin::boneOptionHelp()) supportsOption(option, help);
  }
  const char* className() const override { return "Osteon bone meshes pseudo-loader"; }

  // osgconv asks for an object, osgviewer for a node: both get the bone scene.
  ReadResult readObject(const std::string& file_name, const Options* options) const override {
    return readNode(file_name, options);
  }

  ReadResult readNode(const std::string& file_name, const Options* options) const override {
    if (osgDB::getLowerCaseFileExtension(file_name) != "bones") return ReadResult::FILE_NOT_HANDLED;
    const std::string labels_name = osgDB::getNameLessExtension(file_name);
    std::string path = osgDB::findDataFile(labels_name, options);
    if (path.empty()) return ReadResult(labels_name + ": no such label volume");
    auto params = osteon::bonesplugin::parseBoneOptions(options ? options->getOptionString() : "");
    if (!params) return ReadResult(file_name + ": " + params.error().message);
    auto labels = osteon::io::readLabelVolume(path);
    if (!labels) return ReadResult(labels.error().message);
    auto bones = osteon::mesh::meshBones(*labels, *params);
    if (!bones) return ReadResult(path + ": " + bones.error().message);
    return osteon::osgkit::makeBoneGraph(bones->meshes).get();
  }
};

}  // namespace

REGISTER_OSGPLUGIN(bones, ReaderWriterBones)
