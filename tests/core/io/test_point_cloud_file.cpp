#include "core/io/point_cloud_file.h"

#include "core/io/io_test_support.h"
#include "core/test_support.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace gaze::io {
namespace {

using test::read_bytes;
using test::replaced;
using test::TempDir;
using test::throws_error;
using test::write_bytes;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// `n` points with normals and curvature; point 3 is a missing (NaN) sensor return.
PointCloudData sample_cloud(std::size_t n = 50, bool normals = true, bool curvature = true) {
   PointCloudData cloud;
   std::mt19937 random(3);
   std::uniform_real_distribution<float> u(-1.f, 1.f);
   for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) cloud.xyz.push_back(u(random) * 0.3f);
      if (normals) {
         const float x = u(random), y = u(random), z = u(random), len = std::sqrt(x * x + y * y + z * z) + 1e-6f;
         cloud.normals.insert(cloud.normals.end(), {x / len, y / len, z / len});
      }
      if (curvature) cloud.curvature.push_back(std::fabs(u(random)) * 0.1f);
   }
   if (n > 3) cloud.xyz[9] = cloud.xyz[10] = cloud.xyz[11] = kNaN;
   const double q[4] = {0.1, -0.2, 0.3, 0.9}; // x y z w
   const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
   cloud.viewpoint = {{0.5, -0.25, 0.75}, {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm}};
   return cloud;
}

/// Float arrays equal bit for bit, NaN matching NaN.
::testing::AssertionResult same_values(const std::vector<float> &a, const std::vector<float> &b) {
   if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
   for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
         return ::testing::AssertionFailure() << "element " << i << ": " << a[i] << " vs " << b[i];
   return ::testing::AssertionSuccess();
}

void expect_same_cloud(const PointCloudData &a, const PointCloudData &b) {
   EXPECT_TRUE(same_values(a.xyz, b.xyz));
   EXPECT_TRUE(same_values(a.normals, b.normals));
   EXPECT_TRUE(same_values(a.curvature, b.curvature));
   EXPECT_EQ(a.height, b.height);
   EXPECT_EQ(a.viewpoint.position.x, b.viewpoint.position.x);
   EXPECT_EQ(a.viewpoint.position.y, b.viewpoint.position.y);
   EXPECT_EQ(a.viewpoint.position.z, b.viewpoint.position.z);
   EXPECT_EQ(a.viewpoint.orientation.x, b.viewpoint.orientation.x);
   EXPECT_EQ(a.viewpoint.orientation.y, b.viewpoint.orientation.y);
   EXPECT_EQ(a.viewpoint.orientation.z, b.viewpoint.orientation.z);
   EXPECT_EQ(a.viewpoint.orientation.w, b.viewpoint.orientation.w);
}

std::string byte_at(std::size_t offset) { return "byte " + std::to_string(offset) + ":"; }
std::string line_at(std::size_t line) { return "line " + std::to_string(line) + ":"; }

/// A small hand-written ASCII PCD with the given FIELDS..DATA lines and body.
std::string pcd(const std::string &header, const std::string &body) {
   return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n" + header + body;
}
const std::string kXyzHeader = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                               "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n";

// ------------------------------------------------------------------------------------------------ PCD

TEST(PcdFile, AsciiAndBinaryRoundTripsAreExact) {
   TempDir dir;
   for (const PointCloudData &cloud : {sample_cloud(), sample_cloud(20, false, false), sample_cloud(30, true, false)})
      for (PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary}) {
         const std::string path = dir.file("cloud.pcd");
         save_pcd(cloud, path, encoding);
         const PcdReadResult read = load_pcd(path);
         EXPECT_EQ(read.encoding, encoding);
         expect_same_cloud(cloud, read.cloud);
         EXPECT_EQ(read.non_finite_points, 1u);
         EXPECT_TRUE(read.skipped_fields.empty());
      }
}

TEST(PcdFile, OrganizedAndEmptyCloudsRoundTrip) {
   TempDir dir;
   PointCloudData organized = sample_cloud(50);
   organized.height = 5;
   save_pcd(organized, dir.file("organized.pcd"), PcdEncoding::binary);
   const PcdReadResult read = load_pcd(dir.file("organized.pcd"));
   EXPECT_EQ(read.cloud.height, 5u);
   EXPECT_NE(read_bytes(dir.file("organized.pcd")).find("WIDTH 10\nHEIGHT 5\n"), std::string::npos);

   // An empty view after segmentation is valid; the file has a header and POINTS 0 (PCL loads that;
   // it crashes on a 0-byte file).
   const PointCloudData empty;
   for (PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary}) {
      save_pcd(empty, dir.file("empty.pcd"), encoding);
      EXPECT_NE(read_bytes(dir.file("empty.pcd")).find("POINTS 0\n"), std::string::npos);
      EXPECT_EQ(load_pcd(dir.file("empty.pcd")).cloud.size(), 0u);
   }
}

TEST(PcdFile, WritesTheHeaderPclExpects) {
   const std::string text = format_pcd(sample_cloud(2), PcdEncoding::ascii);
   const std::string expected_header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z curvature\n"
      "SIZE 4 4 4 4 4 4 4\nTYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0.5 -0.25 0.75 ";
   EXPECT_EQ(text.substr(0, expected_header.size()), expected_header);
   EXPECT_NE(text.find("\nPOINTS 2\nDATA ascii\n"), std::string::npos);
}

TEST(PcdFile, RefusesAnEmptyFileNamingIt) {
   TempDir dir;
   write_bytes(dir.file("empty.pcd"), "");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"empty.pcd", "byte 0:", "empty"}, [&] { load_pcd(dir.file("empty.pcd")); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"missing.pcd"}, [&] { load_pcd(dir.file("missing.pcd")); }));
}

TEST(PcdFile, RefusesPointsBeyondTheDataWithTheOffsetOrLine) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(10);
   // Binary: header claims 12 points, data holds 10.
   save_pcd(cloud, dir.file("b.pcd"), PcdEncoding::binary);
   std::string lying = replaced(read_bytes(dir.file("b.pcd")), "WIDTH 10\n", "WIDTH 12\n");
   lying = replaced(lying, "POINTS 10\n", "POINTS 12\n");
   write_bytes(dir.file("b.pcd"), lying);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"b.pcd", byte_at(lying.size()).c_str(), "truncated", "10 whole points"},
                            [&] { load_pcd(dir.file("b.pcd")); }));
   // ASCII: the same lie ends at a line.
   save_pcd(cloud, dir.file("a.pcd"), PcdEncoding::ascii);
   lying = replaced(read_bytes(dir.file("a.pcd")), "WIDTH 10\n", "WIDTH 12\n");
   lying = replaced(lying, "POINTS 10\n", "POINTS 12\n");
   write_bytes(dir.file("a.pcd"), lying);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.pcd", line_at(22).c_str(), "truncated", "after 10 points"},
                            [&] { load_pcd(dir.file("a.pcd")); }));
   // Binary cut mid-record.
   std::string cut = read_bytes(dir.file("b.pcd"));
   cut = replaced(cut, "WIDTH 12\n", "WIDTH 10\n");
   cut = replaced(cut, "POINTS 12\n", "POINTS 10\n");
   cut.resize(cut.size() - 5);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {byte_at(cut.size()).c_str(), "truncated", "9 whole points"},
                            [&] { parse_pcd(cut, "cut.pcd"); }));
}

TEST(PcdFile, RefusesHeadersThatDisagreeWithThemselves) {
   const auto refuses = [](const std::string &text, std::initializer_list<const char *> fragments) {
      return throws_error(GAZE_ERROR_IO, fragments, [&] { parse_pcd(text, "h.pcd"); });
   };
   const std::string body = "1 2 3\n4 5 6\n";
   const std::string good = pcd(kXyzHeader, body);
   EXPECT_EQ(parse_pcd(good, "h.pcd").cloud.size(), 2u);
   EXPECT_TRUE(refuses(replaced(good, "POINTS 2", "POINTS 3"), {"h.pcd", line_at(10).c_str(), "WIDTH 2 x HEIGHT 1"}));
   EXPECT_TRUE(refuses(replaced(good, "SIZE 4 4 4", "SIZE 4 4"), {line_at(4).c_str(), "SIZE has 2 entries but FIELDS has 3"}));
   EXPECT_TRUE(refuses(replaced(good, "TYPE F F F", "TYPE F F F F"), {line_at(5).c_str(), "TYPE has 4 entries"}));
   EXPECT_TRUE(refuses(replaced(good, "COUNT 1 1 1", "COUNT 1 1"), {line_at(6).c_str(), "COUNT has 2 entries"}));
   EXPECT_TRUE(refuses(replaced(good, "COUNT 1 1 1", "COUNT 1 2 1"), {line_at(6).c_str(), "'y' must be TYPE F with COUNT 1"}));
   EXPECT_TRUE(refuses(replaced(good, "TYPE F F F", "TYPE F U F"), {line_at(5).c_str(), "'y' must be TYPE F"}));
   EXPECT_TRUE(refuses(replaced(good, "SIZE 4 4 4", "SIZE 4 3 4"), {line_at(4).c_str(), "not 1, 2, 4 or 8"}));
   EXPECT_TRUE(refuses(replaced(good, "TYPE F F F", "TYPE F F X"), {line_at(5).c_str(), "is not F, I or U"}));
   EXPECT_TRUE(refuses(replaced(good, "SIZE 4 4 4\nTYPE F F F", "SIZE 4 4 2\nTYPE F F F"), {"floats have SIZE 4 or 8"}));
   EXPECT_TRUE(refuses(replaced(good, "FIELDS x y z", "FIELDS x y w"), {line_at(3).c_str(), "no 'z'"}));
   EXPECT_TRUE(refuses(replaced(good, "FIELDS x y z", "FIELDS x y y"), {"listed twice"}));
   EXPECT_TRUE(refuses(replaced(good, "HEIGHT 1\n", ""), {line_at(8).c_str(), "no HEIGHT line before VIEWPOINT"}));
   EXPECT_TRUE(refuses(replaced(good, "VERSION 0.7\n", ""), {"no VERSION line before FIELDS"}));
   EXPECT_TRUE(refuses(pcd(replaced(kXyzHeader, "DATA ascii\n", ""), ""), {"without a DATA line"}));
   EXPECT_TRUE(refuses(replaced(good, "HEIGHT 1\n", "HEIGHT 1\nFOO 1\n"), {line_at(9).c_str(), "unknown header line 'FOO 1'"}));
   EXPECT_TRUE(refuses(replaced(good, "HEIGHT 1\n", "HEIGHT 1\nWIDTH 2\n"), {line_at(9).c_str(), "second WIDTH"}));
   EXPECT_TRUE(refuses(replaced(good, "WIDTH 2\nHEIGHT 1\n", "HEIGHT 1\nWIDTH 2\n"), {line_at(7).c_str(), "no WIDTH line before HEIGHT"}));
   EXPECT_TRUE(refuses(replaced(good, "VERSION 0.7", "VERSION 0.5"), {line_at(2).c_str(), "unsupported VERSION"}));
   EXPECT_TRUE(refuses(replaced(good, "HEIGHT 1", "HEIGHT 0"), {"HEIGHT '0'"}));
   EXPECT_TRUE(refuses(replaced(good, "DATA ascii", "DATA text"), {line_at(11).c_str(), "unknown DATA 'text'"}));
   EXPECT_TRUE(refuses(replaced(good, "DATA ascii", "DATA binary_compressed"), {line_at(11).c_str(), "not supported"}));
   EXPECT_EQ(parse_pcd(replaced(good, "VERSION 0.7", "VERSION .7"), "v.pcd").cloud.size(), 2u);
   EXPECT_EQ(parse_pcd(replaced(good, "COUNT 1 1 1\n", ""), "nocount.pcd").cloud.size(), 2u);
}

TEST(PcdFile, RefusesANonFiniteOrNonUnitViewpoint) {
   const std::string good = pcd(kXyzHeader, "1 2 3\n4 5 6\n");
   for (const char *viewpoint : {"VIEWPOINT 0 0 nan 1 0 0 0", "VIEWPOINT 0 inf 0 1 0 0 0", "VIEWPOINT 0 0 0 nan 0 0 0"})
      EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"v.pcd", line_at(9).c_str(), "VIEWPOINT value", "not finite"},
                               [&] { parse_pcd(replaced(good, "VIEWPOINT 0 0 0 1 0 0 0", viewpoint), "v.pcd"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(9).c_str(), "norm 2"}, [&] {
      parse_pcd(replaced(good, "VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 0 2 0 0 0"), "v.pcd");
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(9).c_str(), "needs 7 values"}, [&] {
      parse_pcd(replaced(good, "VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 0 1"), "v.pcd");
   }));
   // The file's order is qw qx qy qz; ours is x y z w.
   const PcdReadResult read =
      parse_pcd(replaced(good, "VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 1 2 3 0 1 0 0"), "v.pcd");
   EXPECT_EQ(read.cloud.viewpoint.position.z, 3.0);
   EXPECT_EQ(read.cloud.viewpoint.orientation.x, 1.0);
   EXPECT_EQ(read.cloud.viewpoint.orientation.w, 0.0);
}

TEST(PcdFile, AsciiBodiesAreCheckedLineByLine) {
   const std::string header = kXyzHeader;
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(13).c_str(), "'abc'", "field 'y'", "not a number"},
                            [&] { parse_pcd(pcd(header, "1 2 3\n4 abc 6\n"), "a.pcd"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(12).c_str(), "has 2 values", "need 3"},
                            [&] { parse_pcd(pcd(header, "1 2\n4 5 6\n"), "a.pcd"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(14).c_str(), "after the last of the 2 points"},
                            [&] { parse_pcd(pcd(header, "1 2 3\n4 5 6\n7 8 9\n"), "a.pcd"); }));
   // NaN points are sensor data: kept and counted. Blank lines and a missing final newline are fine.
   const PcdReadResult read = parse_pcd(pcd(header, "nan nan nan\n\n4 5 6"), "a.pcd");
   EXPECT_EQ(read.cloud.size(), 2u);
   EXPECT_EQ(read.non_finite_points, 1u);
   EXPECT_TRUE(std::isnan(read.cloud.xyz[0]));
   EXPECT_EQ(read.cloud.xyz[4], 5.0f);
}

TEST(PcdFile, SkipsUnknownFieldsAndReadsDoubles) {
   // x y z as doubles, rgb packed as U 4, intensity with count 2; binary.
   std::string text = "# .PCD v0.7\nVERSION 0.7\nFIELDS x rgb y z intensity\nSIZE 8 4 8 8 4\nTYPE F U F F F\n"
                      "COUNT 1 1 1 1 2\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
   for (int i = 0; i < 2; ++i) {
      const double x = 1.5 + i, y = -2.25, z = 1e-3;
      const std::uint32_t rgb = 0x00ff8800u;
      const float intensity[2] = {0.5f, 0.25f};
      text.append(reinterpret_cast<const char *>(&x), 8);
      text.append(reinterpret_cast<const char *>(&rgb), 4);
      text.append(reinterpret_cast<const char *>(&y), 8);
      text.append(reinterpret_cast<const char *>(&z), 8);
      text.append(reinterpret_cast<const char *>(intensity), 8);
   }
   const PcdReadResult read = parse_pcd(text, "mixed.pcd");
   ASSERT_EQ(read.cloud.size(), 2u);
   EXPECT_EQ(read.cloud.xyz[3], 2.5f);
   EXPECT_EQ(read.cloud.xyz[4], -2.25f);
   EXPECT_EQ(read.cloud.xyz[5], 1e-3f);
   EXPECT_EQ(read.skipped_fields, (std::vector<std::string>{"rgb", "intensity"}));
   EXPECT_EQ(read.cloud.viewpoint.orientation.w, 1.0) << "no VIEWPOINT: identity";
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {byte_at(text.size()).c_str(), "3 bytes after the last of the 2 points"},
                            [&] { parse_pcd(text + "abc", "mixed.pcd"); }));
}

TEST(PcdFile, WriterRefusesMalformedClouds) {
   PointCloudData cloud = sample_cloud(4);
   cloud.xyz.push_back(1.f);
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"not a multiple of 3"}, [&] { format_pcd(cloud, PcdEncoding::ascii); }));
   cloud = sample_cloud(4);
   cloud.normals.pop_back();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"normals hold 11"}, [&] { format_pcd(cloud, PcdEncoding::ascii); }));
   cloud = sample_cloud(4);
   cloud.height = 3;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"rows of height 3"}, [&] { format_ply(cloud, PlyFormat::ascii); }));
   cloud = sample_cloud(4);
   cloud.viewpoint.position.x = std::nan("");
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"viewpoint", "not finite"}, [&] { format_pcd(cloud, PcdEncoding::binary); }));
   cloud = sample_cloud(4);
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"binary_compressed"},
                            [&] { format_pcd(cloud, PcdEncoding::binary_compressed); }));
}

// ------------------------------------------------------------------------------------------------ PLY

TEST(PlyFile, AsciiAndBinaryRoundTripsAreExact) {
   TempDir dir;
   for (const PointCloudData &cloud : {sample_cloud(), sample_cloud(25, false, false)})
      for (PlyFormat format : {PlyFormat::ascii, PlyFormat::binary_little_endian, PlyFormat::binary_big_endian}) {
         const std::string path = dir.file("cloud.ply");
         save_ply(cloud, path, format);
         const PlyReadResult read = load_ply(path);
         EXPECT_EQ(read.format, format);
         expect_same_cloud(cloud, read.cloud);
         EXPECT_EQ(read.non_finite_points, 1u);
         EXPECT_TRUE(read.triangles.empty());
      }
   save_ply(PointCloudData{}, dir.file("empty.ply"));
   EXPECT_EQ(load_ply(dir.file("empty.ply")).cloud.size(), 0u);
}

const std::string kPlyHeader = "ply\nformat ascii 1.0\ncomment hand made\nelement vertex 4\nproperty float x\n"
                               "property float y\nproperty float z\nproperty uchar red\nelement face 2\n"
                               "property list uchar int vertex_indices\nend_header\n";
const std::string kPlyBody = "0 0 0 255\n1 0 0 0\n1 1 0 9\n0 1 0 7\n3 0 1 2\n4 0 1 2 3\n";

TEST(PlyFile, ReadsFacesAsTrianglesAndSkipsOtherProperties) {
   const PlyReadResult read = parse_ply(kPlyHeader + kPlyBody, "mesh.ply");
   EXPECT_EQ(read.cloud.size(), 4u);
   EXPECT_EQ(read.face_count, 2u);
   EXPECT_EQ(read.triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 2, 0, 2, 3}));
   EXPECT_EQ(read.skipped_properties, (std::vector<std::string>{"vertex.red"}));
   EXPECT_EQ(read.cloud.xyz[6], 1.0f);
}

TEST(PlyFile, RefusesFaceIndicesOutOfRangeAtTheLineOrByte) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"mesh.ply", line_at(17).c_str(), "vertex index 4 is outside [0, 4)"},
                            [&] { parse_ply(kPlyHeader + replaced(kPlyBody, "4 0 1 2 3", "4 0 1 2 4"), "mesh.ply"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(17).c_str(), "vertex index -1"},
                            [&] { parse_ply(kPlyHeader + replaced(kPlyBody, "4 0 1 2 3", "4 0 1 2 -1"), "mesh.ply"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {line_at(16).c_str(), "face 0 has 2 vertices"},
                            [&] { parse_ply(kPlyHeader + replaced(kPlyBody, "3 0 1 2", "2 0 1"), "mesh.ply"); }));
   // Binary: header, 4 vertices of 3 floats, then a triangle whose last index is 9.
   std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
   const std::size_t header_size = binary.size();
   const float zero[12] = {};
   binary.append(reinterpret_cast<const char *>(zero), sizeof zero);
   const unsigned char three = 3;
   const std::uint32_t indices[3] = {0, 1, 9};
   binary.append(reinterpret_cast<const char *>(&three), 1);
   binary.append(reinterpret_cast<const char *>(indices), sizeof indices);
   const std::size_t offending = header_size + sizeof zero + 1 + 8;
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"bin.ply", byte_at(offending).c_str(), "vertex index 9 is outside [0, 4)"},
                            [&] { parse_ply(binary, "bin.ply"); }));
}

TEST(PlyFile, RefusesAVertexCountTheDataDoesNotHold) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(10, true, false);
   save_ply(cloud, dir.file("b.ply"), PlyFormat::binary_little_endian);
   const std::string binary = replaced(read_bytes(dir.file("b.ply")), "element vertex 10\n", "element vertex 12\n");
   write_bytes(dir.file("b.ply"), binary);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"b.ply", byte_at(binary.size()).c_str(), "truncated", "'vertex' 10 of 12"},
                            [&] { load_ply(dir.file("b.ply")); }));
   save_ply(cloud, dir.file("a.ply"), PlyFormat::ascii);
   const std::string ascii = replaced(read_bytes(dir.file("a.ply")), "element vertex 10\n", "element vertex 12\n");
   write_bytes(dir.file("a.ply"), ascii);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"a.ply", line_at(23).c_str(), "truncated", "before element 'vertex' 10 of 12"},
                            [&] { load_ply(dir.file("a.ply")); }));
   // Fewer declared than present: data left over.
   const std::string fewer = replaced(binary, "element vertex 12\n", "element vertex 9\n");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"24 bytes after the last element"}, [&] { parse_ply(fewer, "f.ply"); }));
   // A list length that runs past the end of the file.
   std::string list = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
   const std::uint32_t huge = 0xffffffffu;
   list.append(reinterpret_cast<const char *>(&huge), 4);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {byte_at(list.size()).c_str(), "truncated", "4294967295 items"},
                            [&] { parse_ply(list, "list.ply"); }));
   // A huge vertex count is refused without allocating for it.
   const std::string absurd = replaced(binary, "element vertex 12\n", "element vertex 4000000000\n");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"truncated"}, [&] { parse_ply(absurd, "absurd.ply"); }));
}

TEST(PlyFile, RefusesBadMagicFormatAndHeaderLines) {
   const std::string good = kPlyHeader + kPlyBody;
   const auto refuses = [](const std::string &text, std::initializer_list<const char *> fragments) {
      return throws_error(GAZE_ERROR_IO, fragments, [&] { parse_ply(text, "h.ply"); });
   };
   EXPECT_TRUE(refuses("", {"h.ply", "byte 0:", "empty"}));
   EXPECT_TRUE(refuses(replaced(good, "ply\n", "plx\n"), {"h.ply", line_at(1).c_str(), "bad magic"}));
   EXPECT_TRUE(refuses(replaced(good, "format ascii 1.0", "format binary_middle_endian 1.0"),
                       {line_at(2).c_str(), "unknown format 'binary_middle_endian'"}));
   EXPECT_TRUE(refuses(replaced(good, "format ascii 1.0", "format ascii 2.0"), {line_at(2).c_str(), "version"}));
   EXPECT_TRUE(refuses(replaced(good, "property uchar red", "property colour red"), {line_at(8).c_str(), "unknown property type"}));
   EXPECT_TRUE(refuses(replaced(good, "comment hand made", "texture x"), {line_at(3).c_str(), "unknown header line"}));
   EXPECT_TRUE(refuses(replaced(good, "element vertex 4", "element vertices 4"), {"no 'vertex' element"}));
   EXPECT_TRUE(refuses(replaced(good, "property float z\n", ""), {line_at(4).c_str(), "lacks property x, y or z"}));
   EXPECT_TRUE(refuses(replaced(kPlyHeader, "end_header\n", ""), {"byte 180:", "without 'end_header'"}));
   EXPECT_TRUE(refuses(replaced(good, "list uchar int", "list float int"), {"not an integer type"}));
   EXPECT_TRUE(refuses(replaced(good, "0 0 0 255", "0 0 0 256"), {line_at(12).c_str(), "'256' is not a uchar"}));
   EXPECT_TRUE(refuses(replaced(good, "0 0 0 255", "0 zero 0 255"), {line_at(12).c_str(), "'zero' is not a number"}));
   EXPECT_TRUE(refuses(replaced(good, "0 0 0 255", "0 0 0 255 1"), {line_at(12).c_str(), "has 5 values"}));
   EXPECT_TRUE(refuses(replaced(good, "0 0 0 255", "0 0 0"), {line_at(12).c_str(), "before property 'red'"}));
   EXPECT_TRUE(refuses(good + "1 2 3\n", {line_at(18).c_str(), "data after the last element"}));
   EXPECT_TRUE(refuses(replaced(good, "comment hand made", "comment VIEWPOINT 0 0 0 1 0 0 nan"), {line_at(3).c_str(), "not finite"}));
}

TEST(PointCloudFiles, MutatedFilesAreRefusedOrReadNeverCrash) {
   std::mt19937 random(11);
   const std::vector<std::string> seeds = {
      format_pcd(sample_cloud(8), PcdEncoding::ascii), format_pcd(sample_cloud(8), PcdEncoding::binary),
      format_ply(sample_cloud(8), PlyFormat::ascii), format_ply(sample_cloud(8), PlyFormat::binary_big_endian),
      kPlyHeader + kPlyBody};
   int accepted = 0, refused = 0;
   for (std::size_t s = 0; s < seeds.size(); ++s)
      for (int trial = 0; trial < 500; ++trial) {
         std::string bytes = seeds[s];
         for (int e = 0, edits = 1 + int(random() % 3); e < edits && !bytes.empty(); ++e) {
            const std::size_t at = random() % bytes.size();
            switch (random() % 4) {
            case 0: bytes[at] = char(random()); break;
            case 1: bytes[at] = "0123456789 \n-.e"[random() % 15]; break;
            case 2: bytes.erase(at, 1 + random() % 6); break;
            default: bytes.insert(at, 1, "0123456789 \n-.e"[random() % 15]); break;
            }
         }
         try {
            if (s < 2) parse_pcd(bytes, "mutant.pcd");
            else parse_ply(bytes, "mutant.ply");
            ++accepted;
         } catch (const Error &e) {
            EXPECT_EQ(e.status(), GAZE_ERROR_IO) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("mutant.p", 0), 0u) << e.what();
            ++refused;
         }
      }
   EXPECT_GT(accepted, 0);
   EXPECT_GT(refused, 0);
}

} // namespace
} // namespace gaze::io
