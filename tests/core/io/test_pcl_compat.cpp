// PCL 1.13 reads the PCD and PLY files we write, and we read the ones PCL writes.
// Its own executable: only this file sees PCL (kept out of gaze_core and gaze_core_tests).

#include "core/io/point_cloud_file.h"

#include "core/io/io_test_support.h"
#include "core/test_support.h"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

namespace gaze::io {
namespace {

using test::TempDir;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

PointCloudData sample_cloud(bool with_nan) {
   PointCloudData cloud;
   for (int i = 0; i < 24; ++i) {
      const float t = 0.1f * float(i);
      cloud.xyz.insert(cloud.xyz.end(), {std::cos(t) * 0.2f, std::sin(t) * 0.2f, 0.01f * float(i) + 1e-7f});
      cloud.normals.insert(cloud.normals.end(), {std::cos(t), std::sin(t), 0.f});
      cloud.curvature.push_back(0.001f * float(i) + 1.0f / 3.0f);
   }
   if (with_nan) cloud.xyz[3] = cloud.xyz[4] = cloud.xyz[5] = kNaN;
   const double s = std::sqrt(0.5);
   cloud.viewpoint = {{0.25, -0.5, 1.0}, {0.0, 0.0, s, s}}; // 90 degrees about z
   return cloud;
}

/// Equal, or both NaN; within `tolerance` when it is not 0.
bool same(float a, float b, float tolerance = 0) {
   if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
   return tolerance == 0 ? a == b : std::fabs(a - b) <= tolerance * (1 + std::fabs(a));
}

void expect_matches(const PointCloudData &ours, const pcl::PointCloud<pcl::PointNormal> &theirs, float tolerance = 0) {
   ASSERT_EQ(theirs.size(), ours.size());
   for (std::size_t i = 0; i < ours.size(); ++i) {
      const pcl::PointNormal &p = theirs[i];
      EXPECT_TRUE(same(p.x, ours.xyz[3 * i], tolerance) && same(p.y, ours.xyz[3 * i + 1], tolerance) &&
                  same(p.z, ours.xyz[3 * i + 2], tolerance))
         << "point " << i;
      if (!ours.normals.empty()) {
         EXPECT_TRUE(same(p.normal_x, ours.normals[3 * i], tolerance) && same(p.normal_y, ours.normals[3 * i + 1], tolerance) &&
                     same(p.normal_z, ours.normals[3 * i + 2], tolerance))
            << "normal " << i;
      }
      if (!ours.curvature.empty()) {
         EXPECT_TRUE(same(p.curvature, ours.curvature[i], tolerance)) << "curvature " << i;
      }
   }
}

pcl::PointCloud<pcl::PointNormal> to_pcl(const PointCloudData &cloud) {
   pcl::PointCloud<pcl::PointNormal> pc;
   for (std::size_t i = 0; i < cloud.size(); ++i) {
      pcl::PointNormal p;
      p.x = cloud.xyz[3 * i];
      p.y = cloud.xyz[3 * i + 1];
      p.z = cloud.xyz[3 * i + 2];
      p.normal_x = cloud.normals[3 * i];
      p.normal_y = cloud.normals[3 * i + 1];
      p.normal_z = cloud.normals[3 * i + 2];
      p.curvature = cloud.curvature[i];
      pc.push_back(p);
   }
   pc.is_dense = false;
   pc.sensor_origin_ = Eigen::Vector4f(float(cloud.viewpoint.position.x), float(cloud.viewpoint.position.y),
                                       float(cloud.viewpoint.position.z), 0.f);
   pc.sensor_orientation_ = Eigen::Quaternionf(float(cloud.viewpoint.orientation.w), float(cloud.viewpoint.orientation.x),
                                               float(cloud.viewpoint.orientation.y), float(cloud.viewpoint.orientation.z));
   return pc;
}

TEST(PclCompat, PclLoadsOurPcdWithTheViewpoint) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(true);
   for (PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary}) {
      const std::string path = dir.file("ours.pcd");
      save_pcd(cloud, path, encoding);
      pcl::PointCloud<pcl::PointNormal> theirs;
      ASSERT_EQ(pcl::io::loadPCDFile(path, theirs), 0) << pcd_encoding_name(encoding);
      expect_matches(cloud, theirs);
      EXPECT_FALSE(theirs.is_dense);
      EXPECT_EQ(theirs.sensor_origin_.x(), 0.25f);
      EXPECT_EQ(theirs.sensor_origin_.y(), -0.5f);
      EXPECT_EQ(theirs.sensor_origin_.z(), 1.0f);
      EXPECT_FLOAT_EQ(theirs.sensor_orientation_.w(), float(cloud.viewpoint.orientation.w));
      EXPECT_FLOAT_EQ(theirs.sensor_orientation_.z(), float(cloud.viewpoint.orientation.z));
      EXPECT_EQ(theirs.sensor_orientation_.x(), 0.f);
   }
}

TEST(PclCompat, PclLoadsOurEmptyAndOrganizedPcds) {
   TempDir dir;
#if !defined(GAZE_SANITIZE_BUILD)
   // PCL 1.13's loader binds a reference to element 0 of the empty point vector (its templates,
   // compiled into this test): undefined behaviour that UBSan stops, though harmless in practice.
   // The sanitizer build checks our side of the empty file in test_point_cloud_file.cpp instead.
   for (PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary}) {
      save_pcd(PointCloudData{}, dir.file("empty.pcd"), encoding);
      pcl::PointCloud<pcl::PointXYZ> empty;
      EXPECT_EQ(pcl::io::loadPCDFile(dir.file("empty.pcd"), empty), 0);
      EXPECT_EQ(empty.size(), 0u);
   }
#endif
   PointCloudData organized = sample_cloud(true);
   organized.height = 4;
   save_pcd(organized, dir.file("organized.pcd"), PcdEncoding::binary);
   pcl::PointCloud<pcl::PointNormal> theirs;
   ASSERT_EQ(pcl::io::loadPCDFile(dir.file("organized.pcd"), theirs), 0);
   EXPECT_EQ(theirs.height, 4u);
   EXPECT_EQ(theirs.width, 6u);
   expect_matches(organized, theirs);
}

TEST(PclCompat, WeReadPcdsPclWrites) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(true);
   const pcl::PointCloud<pcl::PointNormal> pc = to_pcl(cloud);
   ASSERT_EQ(pcl::io::savePCDFileBinary(dir.file("binary.pcd"), pc), 0);
   ASSERT_EQ(pcl::io::savePCDFileASCII(dir.file("ascii.pcd"), pc), 0);
   ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(dir.file("compressed.pcd"), pc), 0);

   const PcdReadResult binary = load_pcd(dir.file("binary.pcd"));
   EXPECT_EQ(binary.encoding, PcdEncoding::binary);
   EXPECT_EQ(binary.non_finite_points, 1u);
   expect_matches(binary.cloud, pc);
   EXPECT_EQ(binary.cloud.viewpoint.position.y, -0.5);
   // PCL writes VIEWPOINT with 6 significant digits (0.707107): still a unit quaternion within 1e-3.
   EXPECT_NEAR(binary.cloud.viewpoint.orientation.z, cloud.viewpoint.orientation.z, 1e-6);
   EXPECT_TRUE(binary.skipped_fields.empty());

   // PCL writes ASCII floats with 8 significant digits: close, not exact.
   const PcdReadResult ascii = load_pcd(dir.file("ascii.pcd"));
   expect_matches(ascii.cloud, pc, 1e-7f);
   EXPECT_EQ(ascii.non_finite_points, 1u);

   EXPECT_TRUE(test::throws_error(GAZE_ERROR_IO, {"compressed.pcd", "binary_compressed is not supported"},
                                  [&] { load_pcd(dir.file("compressed.pcd")); }));

   pcl::PointCloud<pcl::PointXYZRGBA> colored;
   pcl::PointXYZRGBA p;
   p.x = 1.f;
   p.y = 2.f;
   p.z = 3.f;
   p.rgba = 0xff102030u;
   colored.push_back(p);
   ASSERT_EQ(pcl::io::savePCDFileBinary(dir.file("rgba.pcd"), colored), 0);
   const PcdReadResult rgba = load_pcd(dir.file("rgba.pcd"));
   EXPECT_EQ(rgba.cloud.xyz, (std::vector<float>{1.f, 2.f, 3.f}));
   EXPECT_EQ(rgba.skipped_fields, (std::vector<std::string>{"rgba"}));
}

TEST(PclCompat, PclLoadsOurPly) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(false);
   for (PlyFormat format : {PlyFormat::binary_little_endian, PlyFormat::binary_big_endian, PlyFormat::ascii}) {
      const std::string path = dir.file("ours.ply");
      save_ply(cloud, path, format);
      pcl::PointCloud<pcl::PointNormal> theirs;
      ASSERT_EQ(pcl::io::loadPLYFile(path, theirs), 0) << ply_format_name(format);
      expect_matches(cloud, theirs);
   }
}

TEST(PclCompat, WeReadPlysPclWrites) {
   TempDir dir;
   const PointCloudData cloud = sample_cloud(false);
   const pcl::PointCloud<pcl::PointNormal> pc = to_pcl(cloud);
   ASSERT_EQ(pcl::io::savePLYFileBinary(dir.file("binary.ply"), pc), 0);
   ASSERT_EQ(pcl::io::savePLYFileASCII(dir.file("ascii.ply"), pc), 0);
   const PlyReadResult binary = load_ply(dir.file("binary.ply"));
   expect_matches(binary.cloud, pc);
   const PlyReadResult ascii = load_ply(dir.file("ascii.ply"));
   expect_matches(ascii.cloud, pc, 1e-7f);
   // PCL adds an empty "face" element and a "camera" element (viewpoint and intrinsics), read past.
   EXPECT_EQ(binary.skipped_elements, (std::vector<std::string>{"face", "camera"}));
   EXPECT_EQ(ascii.face_count, 0u);
}

} // namespace
} // namespace gaze::io
