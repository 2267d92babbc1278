// glTF 2.0 binary: what Osteon writes is a valid GLB (header, aligned chunks, the
// accessors a viewer needs) and reads back to the same bones; files of other
// writers (node transforms, 16-bit indices) land in LPS millimetres; broken files
// are refused with what is wrong, at every length.
#include <gtest/gtest.h>

#include <cstring>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"
#include "mesh/MeshExport.h"
#include "mesh/MeshFileCheck.h"
#include "mesh/MeshFormats.h"
#include "support/AnalyticMeshes.h"
#include "support/TempDir.h"

namespace osteon::mesh {
namespace {

const MeshFileFormat& glb() { return *meshFormatNamed("glb"); }

uint32_t word(const std::string& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

std::string writtenGlb(const std::vector<TriangleMesh>& meshes) {
  test::TempDir dir;
  EXPECT_TRUE(writeMeshes(meshes, dir / "bones.glb"));
  auto bytes = readTextFile(dir / "bones.glb");
  EXPECT_TRUE(bytes);
  return bytes ? *bytes : "";
}

std::vector<TriangleMesh> twoBones() {
  TriangleMesh femur = test::cubeMesh("femur", 5, {-12.5f, 30.25f, 101.0f});
  femur.color = {0.9, 0.2, 0.1};
  TriangleMesh tibia = test::cubeMesh("tibia", 3, {20, 0, -40});
  tibia.color = {0.1, 0.5, 0.8};
  return {femur, tibia};
}

// A GLB as another writer makes it: positions in metres, 16-bit indices, a node
// with translation, rotation and scale, the JSON given.
std::string otherWritersGlb(const std::string& json_text, const std::string& bin) {
  std::string j = json_text;
  j.resize((j.size() + 3) & ~size_t{3}, ' ');
  std::string out(12, '\0');
  const auto put = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  put(static_cast<uint32_t>(j.size()));
  put(0x4E4F534A);
  out += j;
  put(static_cast<uint32_t>(bin.size()));
  put(0x004E4942);
  out += bin;
  const uint32_t header[3] = {0x46546C67, 2, static_cast<uint32_t>(out.size())};
  std::memcpy(out.data(), header, 12);
  return out;
}

std::string tetrahedronBin() {
  const float positions[12] = {0, 0, 0, 0.01f, 0, 0, 0, 0.01f, 0, 0, 0, 0.01f};
  const uint16_t indices[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  return std::string(reinterpret_cast<const char*>(positions), 48) +
         std::string(reinterpret_cast<const char*>(indices), 24);
}

const std::string kTetrahedronJson = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
  "nodes":[{"children":[1],"translation":[0.1,0,0]},{"name":"talus","mesh":0,"scale":[2,2,2],"rotation":[0,0,0,1]}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
  "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.9,0.8,0.6,1]}}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}],
  "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],
  "buffers":[{"byteLength":72}]})";

TEST(GlbFile, WhatOsteonWritesIsAValidGlbWithWhatAViewerNeeds) {
  const std::string bytes = writtenGlb(twoBones());
  ASSERT_GE(bytes.size(), 28u);
  EXPECT_EQ(word(bytes, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(word(bytes, 4), 2u);
  EXPECT_EQ(word(bytes, 8), bytes.size());
  const uint32_t json_length = word(bytes, 12);
  EXPECT_EQ(json_length % 4, 0u);
  EXPECT_EQ(word(bytes, 16), 0x4E4F534Au);  // "JSON"
  const nlohmann::json doc = nlohmann::json::parse(bytes.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  EXPECT_EQ(word(bytes, bin_at + 4), 0x004E4942u);  // "BIN"
  EXPECT_EQ(word(bytes, bin_at), bytes.size() - bin_at - 8);
  EXPECT_EQ(doc["buffers"][0]["byteLength"], bytes.size() - bin_at - 8);
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  // The root turns LPS millimetres into glTF metres with +Y up (S) and +Z forward (A = −P).
  EXPECT_EQ(doc["nodes"][0]["matrix"], nlohmann::json({0.001, 0, 0, 0, 0, 0, -0.001, 0, 0, 0.001, 0, 0, 0, 0, 0, 1}));
  ASSERT_EQ(doc["meshes"].size(), 2u);
  EXPECT_EQ(doc["nodes"][1]["name"], "femur");
  EXPECT_EQ(doc["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"][2], 0.8);
  for (const auto& primitive : {doc["meshes"][0]["primitives"][0], doc["meshes"][1]["primitives"][0]}) {
    const auto& position = doc["accessors"][primitive["attributes"]["POSITION"].get<size_t>()];
    EXPECT_TRUE(position.contains("min") && position.contains("max"));  // required for POSITION
    EXPECT_TRUE(primitive["attributes"].contains("NORMAL"));
    EXPECT_EQ(doc["accessors"][primitive["indices"].get<size_t>()]["count"], 36);
  }
  EXPECT_EQ(doc["accessors"][0]["min"], nlohmann::json({-17.5, 25.25, 96.0}));
  for (const auto& view : doc["bufferViews"]) EXPECT_EQ(view["byteOffset"].get<size_t>() % 4, 0u);
}

TEST(GlbFile, ReadsBackTheSameBonesToTheFloat) {
  const std::vector<TriangleMesh> bones = twoBones();
  auto read = glb().read(writtenGlb(bones));
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->size(), 2u);
  for (size_t b = 0; b < 2; ++b) {
    EXPECT_EQ((*read)[b].name, bones[b].name);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ((*read)[b].color[c], bones[b].color[c]);
    EXPECT_EQ((*read)[b].positions, bones[b].positions);
    EXPECT_EQ((*read)[b].indices, bones[b].indices);
  }
  auto facts = checkMeshBytes(writtenGlb(bones), "glb");
  ASSERT_TRUE(facts) << facts.error().message;
  EXPECT_EQ(facts->triangles, 24u);
  EXPECT_EQ(facts->vertices, 16u);
}

TEST(GlbFile, AnotherWritersNodesAndSixteenBitIndicesLandInLpsMillimetres) {
  auto read = glb().read(otherWritersGlb(kTetrahedronJson, tetrahedronBin()));
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->size(), 1u);
  const TriangleMesh& talus = (*read)[0];
  EXPECT_EQ(talus.name, "talus");
  EXPECT_DOUBLE_EQ(talus.color[1], 0.8);
  ASSERT_EQ(talus.positions.size(), 4u);
  EXPECT_EQ(talus.indices, (std::vector<uint32_t>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
  // glTF (X, Y, Z) metres → LPS (1000 X, −1000 Z, 1000 Y) mm, after the parent's
  // 0.1 m along X and the node's scale 2.
  const Point3f expected[4] = {{100, 0, 0}, {120, 0, 0}, {100, 0, 20}, {100, -20, 0}};
  for (int v = 0; v < 4; ++v)
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(talus.positions[v][i], expected[v][i], 1e-4) << v << "," << i;
}

TEST(GlbFile, BrokenFilesAreRefusedWithWhatIsWrongAtEveryLength) {
  const std::string good = writtenGlb({test::cubeMesh("c", 2)});
  for (size_t n = 0; n < good.size(); n += 7) {
    auto facts = checkMeshBytes(std::string_view(good).substr(0, n), "glb");
    EXPECT_FALSE(facts) << n;
  }
  const auto refused = [](const std::string& bytes, const std::string& why) {
    auto facts = checkMeshBytes(bytes, "glb");
    ASSERT_FALSE(facts) << why;
    EXPECT_EQ(facts.error().kind, ErrorKind::BadInput);
    EXPECT_NE(facts.error().message.find(why), std::string::npos) << facts.error().message;
  };
  refused(good.substr(0, 30), "truncated: its header says");
  refused("solid x\n", "not a binary glTF file");
  std::string version = good;
  version[4] = 3;
  refused(version, "version 3");
  const std::string bin = tetrahedronBin();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string j = kTetrahedronJson;
    j.replace(j.find(from), from.size(), to);
    return otherWritersGlb(j, bin);
  };
  refused(with(R"("count":12)", R"("count":14)"), "elements, its buffer view is too short");
  refused(with(R"("byteLength":24)", R"("byteLength":2400)"), "buffer view reaches past the binary chunk");
  refused(with(R"("children":[1])", R"("children":[0])"), "its own ancestor");
  refused(with(R"("material":0)", R"("material":0,"mode":1)"), "only triangles are read");
  refused(with(R"("componentType":5123)", R"("componentType":5126)"), "component type 5126");
  refused(with(R"("scale":[2,2,2])", R"("scale":[2,"x",2])"), "not numbers");
  std::string big_index = bin;
  big_index[48] = 9;
  refused(otherWritersGlb(kTetrahedronJson, big_index), "an index names vertex 9, the primitive has 4");
  refused(otherWritersGlb("{not json", bin), "not valid JSON");
}

}  // namespace
}  // namespace osteon::mesh
