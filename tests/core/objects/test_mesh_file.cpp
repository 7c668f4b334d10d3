// Mesh files (core/objects/mesh_file.h): OBJ, binary and ASCII STL and PLY round trips and
// features, and every malformed case refused naming the file and the line or byte.
#include "core/objects/mesh_file.h"

#include "core/common/error.h"
#include "core/io/io_detail.h"
#include "core/objects/mesh_builder.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/paper_objects.h"
#include "tests/core/io/io_test_support.h"
#include "tests/core/objects/object_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace {

using gaze::MeshReadResult;
using gaze::TriangleMesh;
using gaze::test::TempDir;
using gaze::test::throws_error;
using gaze::test::write_bytes;

bool same_bits(const TriangleMesh &a, const TriangleMesh &b) {
   return a.triangles == b.triangles && a.vertices.size() == b.vertices.size() &&
          std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(float)) == 0;
}

/// A unit-ish tetrahedron, outward.
TriangleMesh tetrahedron() {
   TriangleMesh m;
   m.vertices = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0, 0, 0, 0.1f};
   m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
   return m;
}

std::string binary_stl(const std::vector<std::array<float, 9>> &triangles, uint32_t declared) {
   std::string out(80, ' ');
   gaze::io::detail::append_little_endian<uint32_t>(out, declared);
   for (const auto &t : triangles) {
      for (int k = 0; k < 3; ++k) gaze::io::detail::append_little_endian<float>(out, 0.0f);
      for (float v : t) gaze::io::detail::append_little_endian<float>(out, v);
      gaze::io::detail::append_little_endian<uint16_t>(out, 0);
   }
   return out;
}

const char *kAsciiPly = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                        "4 0 3 2 1\n3 0 1 4\n3 1 2 4\n";

TEST(MeshFile, ObjRoundTripIsBitExact) {
   TempDir dir;
   for (const std::string id : {"mug1", "dustpan", "toothpaste"}) {
      const TriangleMesh mesh = gaze::make_paper_object(id, 5).mesh;
      const std::string path = dir.file(id + ".obj");
      gaze::save_obj(mesh, path);
      const MeshReadResult read = gaze::load_mesh(path);
      EXPECT_TRUE(same_bits(read.mesh, mesh)) << id;
      EXPECT_EQ(read.report.format, "obj");
      EXPECT_EQ(read.report.faces, mesh.triangle_count());
      EXPECT_EQ(read.report.degenerate_triangles, 0u);
      EXPECT_EQ(read.report.skipped_lines, 0u);  // the header is a comment
   }
   EXPECT_EQ(dir.entries().size(), 3u) << "no temporary files left";
}

TEST(MeshFile, StlBinaryRoundTripMergesCornersBackIntoTheMesh) {
   TempDir dir;
   const TriangleMesh mesh = gaze::make_paper_object("coke").mesh;
   const std::string path = dir.file("coke.STL");
   gaze::save_stl(mesh, path);
   const std::string bytes = gaze::test::read_bytes(path);
   EXPECT_EQ(bytes.size(), 84 + 50 * mesh.triangle_count());
   EXPECT_NE(bytes.substr(0, 5), "solid");
   const MeshReadResult read = gaze::load_mesh(path);
   EXPECT_EQ(read.report.format, "stl-binary");
   // Same triangles over the same corners (the reader numbers vertices in order of first use).
   ASSERT_EQ(read.mesh.vertex_count(), mesh.vertex_count());
   ASSERT_EQ(read.mesh.triangle_count(), mesh.triangle_count());
   for (size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k)
         ASSERT_EQ(read.mesh.vertices[3 * read.mesh.triangles[i] + k], mesh.vertices[3 * mesh.triangles[i] + k]) << "corner " << i;
   EXPECT_EQ(read.report.merged_vertices, 3 * mesh.triangle_count() - mesh.vertex_count());
   EXPECT_TRUE(gaze::edge_report(read.mesh).closed());
}

TEST(MeshFile, StlAsciiIsReadWithPolygonsAndSeveralSolids) {
   const std::string text = "solid tet\n"
                            "  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 0 0.1 0\n      vertex 0.1 0 0\n"
                            "    endloop\n  endfacet\n"
                            "  facet normal 0 -1 0\n    outer loop\n      vertex 0 0 0\n      vertex 0.1 0 0\n      vertex 0 0 0.1\n"
                            "    endloop\n  endfacet\n"
                            "endsolid tet\n"
                            "solid rest\r\n"
                            "  facet normal -1 0 0\r\n    outer loop\r\n      vertex 0 0 0\r\n      vertex 0 0 0.1\r\n      vertex 0 0.1 0\r\n"
                            "    endloop\r\n  endfacet\r\n"
                            "  facet normal 1 1 1\n    outer loop\n      vertex 0.1 0 0\n      vertex 0 0.1 0\n      vertex 0 0 0.1\n"
                            "    endloop\n  endfacet\n"
                            "endsolid rest\n";
   const MeshReadResult read = gaze::parse_stl(text, "tet.stl");
   EXPECT_EQ(read.report.format, "stl-ascii");
   EXPECT_EQ(read.report.faces, 4u);
   EXPECT_EQ(read.mesh.vertex_count(), 4u);
   EXPECT_TRUE(gaze::edge_report(read.mesh).closed());
   EXPECT_NEAR(gaze::signed_volume(read.mesh), 0.1 * 0.1 * 0.1 / 6, 1e-9);
   // A quad facet is fan-triangulated.
   const std::string quad = "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
                            "endloop\nendfacet\nendsolid q\n";
   EXPECT_EQ(gaze::parse_stl(quad, "q.stl").mesh.triangle_count(), 2u);
}

TEST(MeshFile, BinaryStlWhoseHeaderStartsWithSolidIsStillBinary) {
   std::string bytes = binary_stl({{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}}, 1);
   bytes.replace(0, 6, "solid ");
   const MeshReadResult read = gaze::parse_stl(bytes, "named.stl");
   EXPECT_EQ(read.report.format, "stl-binary");
   EXPECT_EQ(read.mesh.triangle_count(), 1u);
}

TEST(MeshFile, PlyAsciiAndBinaryMeshesLoadThroughCoreIo) {
   TempDir dir;
   write_bytes(dir.file("pyramid.ply"), kAsciiPly);
   const MeshReadResult ascii = gaze::load_mesh(dir.file("pyramid.ply"));
   EXPECT_EQ(ascii.report.format, "ply-ascii");
   EXPECT_EQ(ascii.report.faces, 3u);
   EXPECT_EQ(ascii.mesh.vertex_count(), 5u);
   EXPECT_EQ(ascii.mesh.triangles, (std::vector<uint32_t>{0, 3, 2, 0, 2, 1, 0, 1, 4, 1, 2, 4}));

   std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 4\nproperty list uchar uint vertex_indices\nend_header\n";
   const TriangleMesh tet = tetrahedron();
   for (float v : tet.vertices) gaze::io::detail::append_little_endian<float>(binary, v);
   for (size_t t = 0; t < 4; ++t) {
      binary.push_back(3);
      for (int k = 0; k < 3; ++k) gaze::io::detail::append_little_endian<uint32_t>(binary, tet.triangles[3 * t + k]);
   }
   const MeshReadResult read = gaze::parse_ply_mesh(binary, "tet.ply");
   EXPECT_EQ(read.report.format, "ply-binary_little_endian");
   EXPECT_TRUE(same_bits(read.mesh, tet));
}

TEST(MeshFile, PlyRoundTripOfAPaperMeshIsBitExact) {
   // core/io writes PLY vertices only, so the test writes the faces itself (binary, big endian too).
   const TriangleMesh mesh = gaze::make_paper_object("jug", 11).mesh;
   for (const bool big : {false, true}) {
      std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                          " 1.0\nelement vertex " + std::to_string(mesh.vertex_count()) +
                          "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                          std::to_string(mesh.triangle_count()) + "\nproperty list uchar int vertex_indices\nend_header\n";
      const auto put = [&](auto value) {
         char b[sizeof value];
         std::memcpy(b, &value, sizeof value);
         if (big) std::reverse(b, b + sizeof value);
         bytes.append(b, sizeof value);
      };
      for (float v : mesh.vertices) put(v);
      for (size_t t = 0; t < mesh.triangle_count(); ++t) {
         bytes.push_back(3);
         for (int k = 0; k < 3; ++k) put(static_cast<int32_t>(mesh.triangles[3 * t + k]));
      }
      TempDir dir;
      write_bytes(dir.file("jug.ply"), bytes);
      const MeshReadResult read = gaze::load_mesh(dir.file("jug.ply"));
      EXPECT_TRUE(same_bits(read.mesh, mesh)) << (big ? "big" : "little") << " endian";
      EXPECT_EQ(read.report.faces, mesh.triangle_count());
   }
}

TEST(MeshFile, ObjPolygonsNegativeIndicesAndIgnoredLines) {
   const std::string text = "# a quad and a triangle\nmtllib x.mtl\no thing\n"
                            "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\n"
                            "vt 0 0\nvn 0 0 1\ng side\ns off\nusemtl red\n"
                            "f 1/1/1 2/2/1 3//1 4\n"
                            "v 0.5 0.5 1\n"
                            "f -5 -4 -1   # relative to the last vertex\n";
   const MeshReadResult read = gaze::parse_obj(text, "quad.obj");
   EXPECT_EQ(read.report.faces, 2u);
   EXPECT_EQ(read.report.skipped_lines, 7u);  // mtllib o vt vn g s usemtl; comments are not lines
   EXPECT_EQ(read.mesh.vertex_count(), 5u);
   EXPECT_EQ(read.mesh.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 1, 4}));
}

TEST(MeshFile, DegenerateTrianglesAreDroppedAndCounted) {
   const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                            "f 1 2 3\nf 1 1 2\nf 1 2 4\n";
   const MeshReadResult read = gaze::parse_obj(text, "thin.obj");
   EXPECT_EQ(read.report.faces, 3u);
   EXPECT_EQ(read.report.degenerate_triangles, 2u);
   EXPECT_EQ(read.mesh.triangles, (std::vector<uint32_t>{0, 1, 2}));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"flat.obj", "all 2 triangles are degenerate"},
                            [] { gaze::parse_obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 3 3 1\n", "flat.obj"); }));
   // STL: a facet with two identical corners.
   const std::string stl = binary_stl({{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}, {0, 0, 0, 0, 0, 0, 0, 0.1f, 0}}, 2);
   EXPECT_EQ(gaze::parse_stl(stl, "d.stl").report.degenerate_triangles, 1u);
}

TEST(MeshFile, ObjBadIndexIsRefusedNamingTheFileAndLine) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj: line 4:", "vertex index 4", "3 vertices"},
                            [] { gaze::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj: line 2:", "vertex index 0"}, [] { gaze::parse_obj("v 0 0 0\nf 0 1 1\n", "bad.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj: line 4:", "vertex index -4"},
                            [] { gaze::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "bad.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj: line 1:", "'a/1'", "not an index"}, [] { gaze::parse_obj("f a/1 2 3\n", "bad.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj: line 2:", "at least 3"}, [] { gaze::parse_obj("v 0 0 0\nf 1 1\n", "bad.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.obj", "no faces"}, [] { gaze::parse_obj("v 0 0 0\n", "bad.obj"); }));
}

TEST(MeshFile, NanVertexIsRefusedNamingTheFileAndLineOrByte) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"nan.obj: line 2:", "'nan'", "not finite"},
                            [] { gaze::parse_obj("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"big.obj: line 1:", "not finite"}, [] { gaze::parse_obj("v 1e39 0 0\n", "big.obj"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"word.obj: line 1:", "'x'", "not a number"}, [] { gaze::parse_obj("v x 0 0\n", "word.obj"); }));
   // Binary STL: triangle 1, corner 2 starts at 84 + 50 + 12 + 24.
   const std::string stl = binary_stl({{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}, {0, 0, 0, 0.1f, 0, 0, 0, NAN, 0}}, 2);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"nan.stl: byte 170:", "triangle 1 corner 2", "non-finite"}, [&] { gaze::parse_stl(stl, "nan.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"nan.stl: line 5:", "'-nan'", "not finite"}, [] {
      gaze::parse_stl("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex -nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n", "nan.stl");
   }));
   std::string ply = kAsciiPly;
   ply.replace(ply.find("1 1 0\n"), 6, "1 inf 0\n");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"nan.ply", "vertex 2", "non-finite"}, [&] { gaze::parse_ply_mesh(ply, "nan.ply"); }));
}

TEST(MeshFile, TruncatedOrOverlongBinaryStlIsRefusedNamingTheByte) {
   const std::string full = binary_stl({{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}, {0, 0, 0, 0.1f, 0, 0, 0, 0, 0.1f}}, 2);
   const std::string cut = full.substr(0, full.size() - 7);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"cut.stl: byte 177:", "truncated", "declares 2 triangles (184 bytes)", "inside triangle 1"},
                            [&] { gaze::parse_stl(cut, "cut.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"short.stl: byte 40:", "truncated", "80-byte header"},
                            [&] { gaze::parse_stl(full.substr(0, 40), "short.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"long.stl: byte 184:", "3 bytes after the last of the 2 triangles"},
                            [&] { gaze::parse_stl(full + "xyz", "long.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"none.stl: byte 80:", "0 triangles"}, [&] { gaze::parse_stl(binary_stl({}, 0), "none.stl"); }));
   // A file on disk is named by its path.
   TempDir dir;
   write_bytes(dir.file("cut.stl"), cut);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {dir.file("cut.stl").c_str(), "byte 177"}, [&] { gaze::load_mesh(dir.file("cut.stl")); }));
}

TEST(MeshFile, MalformedAsciiStlIsRefusedNamingTheLine) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.stl: line 3:", "expected 'outer loop'"},
                            [] { gaze::parse_stl("solid a\nfacet normal 0 0 1\nloop\n", "a.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.stl: line 6:", "at least 3 vertices"}, [] {
      gaze::parse_stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n", "a.stl");
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.stl: line 2:", "no 'endsolid'"}, [] { gaze::parse_stl("solid a\n", "a.stl"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.stl: line 2:", "expected 'facet' or 'endsolid'", "'vertex'"},
                            [] { gaze::parse_stl("solid a\nvertex 0 0 0\n", "a.stl"); }));
}

TEST(MeshFile, EmptyFilesAreRefusedNamingTheFile) {
   TempDir dir;
   for (const std::string name : {"empty.obj", "empty.stl", "empty.ply", "EMPTY.OBJ"}) {
      write_bytes(dir.file(name), "");
      EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {dir.file(name).c_str(), "empty file"}, [&] { gaze::load_mesh(dir.file(name)); })) << name;
   }
}

TEST(MeshFile, PlyErrorsComeFromCoreIoWithTheLineAndPointCloudsAreNotMeshes) {
   std::string bad = kAsciiPly;
   bad.replace(bad.find("3 1 2 4\n"), 8, "3 1 2 5\n");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bad.ply: line 17:", "vertex index 5"}, [&] { gaze::parse_ply_mesh(bad, "bad.ply"); }));
   const std::string cloud = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                             "end_header\n0 0 0\n";
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"cloud.ply", "no faces"}, [&] { gaze::parse_ply_mesh(cloud, "cloud.ply"); }));
}

TEST(MeshFile, MissingFileIsNotFoundAndUnknownExtensionIsRefused) {
   TempDir dir;
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"missing.obj", "no such file"}, [&] { gaze::load_mesh(dir.file("missing.obj")); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"mesh.off", "'.off'", ".obj, .stl, .ply"}, [&] { gaze::load_mesh(dir.file("mesh.off")); }));
}

TEST(MeshFile, WritersRefuseABadMeshAndAnUnwritablePath) {
   TriangleMesh bad = tetrahedron();
   bad.triangles[0] = 9;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"format_obj", "vertex 9"}, [&] { gaze::format_obj(bad); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"format_stl", "vertex 9"}, [&] { gaze::format_stl(bad); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"/nonexistent-dir/x.obj"}, [] { gaze::save_obj(tetrahedron(), "/nonexistent-dir/x.obj"); }));
}

} // namespace
