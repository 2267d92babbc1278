// The checks a mesh file's bytes pass before osgDB reads them: good files give
// their triangle counts, every kind of broken file one line saying what is wrong.
#include <gtest/gtest.h>

#include <cstring>

#include "common/TextFile.h"
#include "mesh/MeshExport.h"
#include "mesh/MeshFileCheck.h"
#include "support/AnalyticMeshes.h"
#include "support/TempDir.h"

namespace osteon::mesh {
namespace {

std::string written(const std::vector<TriangleMesh>& meshes, const std::string& name) {
  test::TempDir dir;
  EXPECT_TRUE(writeMeshes(meshes, dir / name));
  auto bytes = readTextFile(dir / name);
  EXPECT_TRUE(bytes);
  return bytes ? *bytes : "";
}

const std::string kAsciiCube =  // two triangles of a square, as CAD programs write ASCII STL
    "solid square\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 1 1 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n"
    "    endloop\n  endfacet\n"
    "endsolid square\n";

void expectRefused(std::string_view bytes, std::string_view format, const std::string& why) {
  auto facts = checkMeshBytes(bytes, format);
  ASSERT_FALSE(facts) << why;
  EXPECT_EQ(facts.error().kind, ErrorKind::BadInput);
  EXPECT_NE(facts.error().message.find(why), std::string::npos) << facts.error().message;
}

TEST(MeshFileCheck, FilesOsteonWritesGiveTheirTriangleCounts) {
  const std::vector<TriangleMesh> two = {test::cubeMesh("a", 5), test::cubeMesh("b", 3, {20, 0, 0})};
  for (const MeshFileFormat& format : meshFileFormats()) {
    const std::string name = std::string("b.") + format.name;
    auto facts = checkMeshBytes(written(two, name), format.name);
    ASSERT_TRUE(facts) << name << ": " << facts.error().message;
    EXPECT_EQ(facts->triangles, 24u) << name;
  }
  auto ascii = checkMeshBytes(kAsciiCube, "stl");
  ASSERT_TRUE(ascii) << ascii.error().message;
  EXPECT_EQ(ascii->triangles, 2u);
}

TEST(MeshFileCheck, PolygonsCountAsTheirFansAndOtherWritersLayoutsAreRead) {
  // An OBJ quad with texture and normal references, and a negative (relative) index.
  auto obj = checkMeshBytes(
      "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -3//1 -2//1\n",
      "obj");
  ASSERT_TRUE(obj) << obj.error().message;
  EXPECT_EQ(obj->triangles, 3u);
  EXPECT_EQ(obj->vertices, 4u);
  auto ply = checkMeshBytes(
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
      "ply");
  ASSERT_TRUE(ply) << ply.error().message;
  EXPECT_EQ(ply->triangles, 2u);
}

TEST(MeshFileCheck, ATruncatedBinaryStlIsRefusedAtEveryLength) {
  const std::string stl = written({test::cubeMesh("a", 5)}, "a.stl");  // 84 + 12 × 50 bytes
  ASSERT_EQ(stl.size(), 684u);
  for (size_t n = 84; n < stl.size(); n += 7)
    expectRefused(std::string_view(stl).substr(0, n), "stl", "truncated binary STL: its header says 12 triangles");
  expectRefused(std::string_view(stl).substr(0, 40), "stl", "too short for an STL file (40 bytes");
  std::string longer = stl + std::string(50, '\0');  // more triangles than the header says
  expectRefused(longer, "stl", "the file has 734 bytes");
  std::string nan = stl;
  const float bad = std::nanf("");
  std::memcpy(&nan[84 + 50 * 3 + 12], &bad, 4);
  expectRefused(nan, "stl", "triangle 4 has a coordinate that is not a number");
  std::string none(84, '\0');
  expectRefused(none, "stl", "binary STL: holds no triangles");
}

TEST(MeshFileCheck, BrokenAsciiStlSaysWhatAndWhere) {
  expectRefused("solid empty\nendsolid empty\n", "stl", "ASCII STL: holds no triangles");
  expectRefused("", "stl", "too short for an STL file (0 bytes");
  expectRefused(kAsciiCube.substr(0, kAsciiCube.rfind("endsolid")), "stl", "ends before 'endsolid'");
  expectRefused(kAsciiCube.substr(0, kAsciiCube.size() - 20), "stl",
                "facet 2 (line 9): not closed by 'endloop' and 'endfacet'");
  expectRefused(kAsciiCube.substr(0, kAsciiCube.find("vertex 1 1 0")), "stl",
                "facet 1 (line 2): fewer than three vertices");
  std::string bad = kAsciiCube;
  bad.replace(bad.find("vertex 1 0 0"), 12, "vertex 1 x 0");
  expectRefused(bad, "stl", "facet 1 (line 2): vertex 2 is not three numbers");
}

TEST(MeshFileCheck, BrokenObjSaysWhichLine) {
  expectRefused("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n", "obj", "OBJ line 4: a face names vertex 9, the file has 3");
  expectRefused("v 0 0 0\nv 1 0 0\nf 1 2\n", "obj", "OBJ line 3: a face of 2 corners");
  expectRefused("v 0 0 0\nv 1 0 nan\n", "obj", "OBJ line 2: a vertex is not three numbers");
  expectRefused("v 0 0 0\nf -3 1 1\n", "obj", "reaches before the first vertex");
  expectRefused("v 0 0 0\nf -9223372036854775808 1 1\n", "obj", "reaches before the first vertex");
  expectRefused("v 0 0 0\nf 1 a 1\n", "obj", "'a' is not a vertex number");
  expectRefused("# only a comment\n", "obj", "OBJ: holds no faces");
}

TEST(MeshFileCheck, BrokenPlySaysWhatIsMissing) {
  const std::string ply = written({test::cubeMesh("a", 5)}, "a.ply");
  const size_t body = ply.find("end_header\n") + 11;
  for (size_t n = body; n < ply.size(); n += 5) {
    auto facts = checkMeshBytes(std::string_view(ply).substr(0, n), "ply");
    ASSERT_FALSE(facts) << n;
    EXPECT_NE(facts.error().message.find("truncated"), std::string::npos) << n << ": " << facts.error().message;
  }
  std::string huge = ply;
  huge.replace(huge.find("element face 12"), 15, "element face 4000000000");
  expectRefused(huge, "ply", "the header says 4,000,000,000 face elements, the file is too short");
  std::string out_of_range = ply;
  out_of_range[out_of_range.size() - 4] = 9;  // the last face's last corner: vertex 9 of 8
  expectRefused(out_of_range, "ply", "PLY face 12: names vertex 9, the file has 8");
  expectRefused(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0\n1\n2\n3 0 1 1e300\n",
      "ply", "PLY face 1: names vertex 1e+300, the file has 3");
  expectRefused(ply.substr(0, body - 11), "ply", "no 'ply … end_header' header");
  expectRefused("ply\nformat binary_middle_endian 1.0\nend_header\n", "ply", "unknown format");
  expectRefused("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "ply",
                "PLY: holds no faces");
  expectRefused(ply + "x", "ply", "data after the last element");
}

TEST(MeshFileCheck, WhatTheReaderGaveIsComparedAndOpenOrDegenerateSurfacesWarned) {
  TriangleMesh cube = test::cubeMesh("a", 5);
  std::vector<std::string> warnings;
  EXPECT_TRUE(checkReadMesh(cube, MeshFileFacts{12, 36}, "a.stl", warnings));
  EXPECT_TRUE(warnings.empty());
  auto fewer = checkReadMesh(cube, MeshFileFacts{20, 60}, "a.stl", warnings);
  ASSERT_FALSE(fewer);
  EXPECT_EQ(fewer.error().message, "a.stl: the reader gave 12 of the 20 triangles the file holds");

  TriangleMesh open = cube;
  open.indices.resize(open.indices.size() - 3);        // one triangle gone: three open edges
  open.indices.insert(open.indices.end(), {0, 0, 1});  // and a degenerate one
  EXPECT_TRUE(checkReadMesh(open, MeshFileFacts{12, 36}, "a.stl", warnings));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "a.stl: 1 degenerate (zero-area) triangles");
  EXPECT_NE(warnings[1].find("a.stl: the surface is not closed"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("distances and overlaps assume closed surfaces"), std::string::npos);
}

TEST(MeshFileCheck, AFileIsNamedInItsError) {
  test::TempDir dir;
  test::writeBytes(dir / "femur.stl", std::string(100, '\1'));
  auto facts = checkMeshFile(dir / "femur.stl");
  ASSERT_FALSE(facts);
  EXPECT_EQ(facts.error().message.find((dir / "femur.stl").string() + ": truncated binary STL"), 0u)
      << facts.error().message;
}

}  // namespace
}  // namespace osteon::mesh
