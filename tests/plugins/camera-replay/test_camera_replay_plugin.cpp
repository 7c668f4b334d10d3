// gaze.camera.replay, the real plugin file loaded through the host: sessions written here (raw,
// 16-bit PNG and PCD frames) are served back exactly at their poses; a pose off the recording is
// GAZE_ERROR_NOT_FOUND naming the nearest frame; every malformed session is refused at create time
// naming the file and the key.
#include "core/io/point_cloud_file.h"
#include "core/plugin/camera_call.h"
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"
#include "plugins/camera-replay/pose_distance.h"
#include "tests/plugins/camera-replay/session_writer.h"

#include <gaze/ext/camera.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace gaze {
namespace {

using camera_replay::test::SessionFolder;
using camera_replay::test::grey_png;
using camera_replay::test::intrinsics_json;
using camera_replay::test::pose_json;
using camera_replay::test::raw_depth;
using nlohmann::json;

const gaze_intrinsics_t kSmall = {8, 6, 5.0, 5.5, 3.5, 2.5, 0.1, 5.0};

gaze_pose_t pose_about(double ax, double ay, double az, double angle, gaze_vec3_t position) {
   const double n = std::sqrt(ax * ax + ay * ay + az * az), s = std::sin(angle / 2) / n;
   return {position, {ax * s, ay * s, az * s, std::cos(angle / 2)}};
}

const gaze_pose_t kPoseA = pose_about(1, 0, 0, 2.6, {0.45, -0.1, 0.35});
const gaze_pose_t kPoseB = pose_about(0.3, 1, 0.2, 2.0, {-0.2, 0.4, 0.5});
const gaze_pose_t kPoseC = pose_about(0, 0, 1, 0.7, {0.1, 0.1, 0.6});

/// A depth image with every kind of pixel: a ramp, zeros and NaNs (invalid) and odd floats.
std::vector<float> pattern(float offset) {
   std::vector<float> depth(kSmall.width * kSmall.height);
   for (size_t i = 0; i < depth.size(); ++i) depth[i] = offset + 0.0123456f * static_cast<float>(i);
   depth[3] = 0.0f;
   depth[10] = std::numeric_limits<float>::quiet_NaN();
   depth[20] = std::nextafter(1.0f, 2.0f);
   return depth;
}

json raw_frame(const gaze_pose_t &pose, const char *file, int view) {
   return {{"pose", pose_json(pose)}, {"view", view}, {"depth_raw", file}};
}

/// A session.json; the frames as a vector, since a braced list of one json would not be an array.
json index_of(const std::vector<json> &frames, const gaze_intrinsics_t &k = kSmall) {
   return {{"format", "gaze.session/1"}, {"intrinsics", intrinsics_json(k)}, {"frames", json(frames)}};
}

/// A sink that copies every frame it is given.
struct CopyingSink {
   int depth_pushes = 0, cloud_pushes = 0;
   gaze_depth_frame_t last{};
   std::vector<float> depth, points;
   gaze_vec3_t origin{};

   gaze_frame_sink_t table() {
      return {this,
              [](const gaze_frame_sink_t *sink, const gaze_depth_frame_t *f) -> gaze_status_t {
                 auto *self = static_cast<CopyingSink *>(sink->context);
                 ++self->depth_pushes;
                 self->last = *f;
                 self->depth.assign(f->depth, f->depth + f->intrinsics.width * f->intrinsics.height);
                 return GAZE_OK;
              },
              [](const gaze_frame_sink_t *sink, const gaze_cloud_t *c) -> gaze_status_t {
                 auto *self = static_cast<CopyingSink *>(sink->context);
                 ++self->cloud_pushes;
                 self->points.assign(c->positions, c->positions + 3 * c->count);
                 self->origin = c->sensor_origin;
                 return GAZE_OK;
              }};
   }
};

bool bit_equal(const std::vector<float> &a, const std::vector<float> &b) {
   return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

class CameraReplayPlugin : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_CAMERA_REPLAY_PLUGIN); }

   std::unique_ptr<ComponentInstance> create(const json &config) const {
      return host_.create("gaze.camera.replay", config.dump().c_str());
   }
   static const gaze_camera_t &camera(const ComponentInstance &instance) {
      return *static_cast<const gaze_camera_t *>(instance.kind_interface());
   }
   static gaze_status_t capture(const ComponentInstance &instance, const gaze_pose_t &pose, CopyingSink &sink,
                                std::string *text = nullptr) {
      char buffer[2048] = {0};
      gaze_message_t message = {buffer, sizeof buffer};
      const gaze_frame_sink_t table = sink.table();
      const gaze_status_t status = camera(instance).capture(&instance.component(), &pose, 5, &table, &message);
      if (text) *text = buffer;
      return status;
   }

   PluginHost host_;
};

TEST_F(CameraReplayPlugin, DescribesItselfAsADeterministicReentrantCamera) {
   const ComponentRecord *record = host_.find("gaze.camera.replay");
   ASSERT_NE(record, nullptr);
   EXPECT_EQ(record->descriptor->kind, GAZE_KIND_CAMERA);
   EXPECT_EQ(record->features, "deterministic reentrant");
   const json params = json::parse(record->params_json);
   std::vector<std::string> names;
   for (const auto &p : params) names.push_back(p["name"]);
   EXPECT_EQ(names, (std::vector<std::string>{"session", "position_tolerance", "angle_tolerance"}));
   EXPECT_EQ(params[1]["default"], 0.001);
   EXPECT_EQ(params[2]["default"], 0.002);
}

TEST_F(CameraReplayPlugin, ServesRawFramesBitExactAtTheirPoses) {
   SessionFolder folder("raw");
   folder.write("a.f32", raw_depth(pattern(0.5f)));
   folder.write("b.f32", raw_depth(pattern(1.5f)));
   folder.write_index(index_of({raw_frame(kPoseA, "a.f32", 0), raw_frame(kPoseB, "b.f32", 1)}));
   for (const std::string &session : {folder.str(), folder.str() + "/session.json"}) {
      const auto instance = create({{"session", session}});
      gaze_intrinsics_t k{};
      ASSERT_EQ(camera(*instance).get_intrinsics(&instance->component(), &k, nullptr), GAZE_OK);
      EXPECT_EQ(std::memcmp(&k, &kSmall, sizeof k), 0);
      CopyingSink sink;
      ASSERT_EQ(capture(*instance, kPoseB, sink), GAZE_OK);
      EXPECT_TRUE(bit_equal(sink.depth, pattern(1.5f)));
      ASSERT_EQ(capture(*instance, kPoseA, sink), GAZE_OK);
      EXPECT_TRUE(bit_equal(sink.depth, pattern(0.5f)));
      EXPECT_EQ(sink.depth_pushes, 2);
      EXPECT_EQ(sink.last.row_stride, 8u * sizeof(float));
      EXPECT_EQ(std::memcmp(&sink.last.camera_pose, &kPoseA, sizeof kPoseA), 0);
   }
   // Through the host's checked capture as well (no negative depths, one push, valid intrinsics).
   const auto instance = create({{"session", folder.str()}});
   const CapturedFrame frame = capture_frame(*instance, kPoseB, 1);
   EXPECT_TRUE(bit_equal(frame.depth, pattern(1.5f)));
}

TEST_F(CameraReplayPlugin, MatchesWithinTheTolerancesAndNamesTheNearestFrameOtherwise) {
   SessionFolder folder("tolerance");
   folder.write("a.f32", raw_depth(pattern(0.5f)));
   folder.write("b.f32", raw_depth(pattern(1.5f)));
   folder.write_index(index_of({raw_frame(kPoseA, "a.f32", 4), raw_frame(kPoseB, "b.f32", 7)}));
   const auto instance = create({{"session", folder.str()}});
   CopyingSink sink;
   gaze_pose_t near = kPoseB;
   near.position.x += 0.0006;
   near = camera_replay::normalised({near.position, {near.orientation.x + 0.0005, near.orientation.y, near.orientation.z,
                                                     near.orientation.w}});
   ASSERT_EQ(capture(*instance, near, sink), GAZE_OK);
   EXPECT_TRUE(bit_equal(sink.depth, pattern(1.5f)));
   EXPECT_EQ(std::memcmp(&sink.last.camera_pose, &kPoseB, sizeof kPoseB), 0);  // the recorded pose

   gaze_pose_t off = kPoseB;
   off.position.z += 0.005;
   std::string text;
   EXPECT_EQ(capture(*instance, off, sink, &text), GAZE_ERROR_NOT_FOUND);
   for (const char *fragment : {"no recorded frame within 0.001 m and 0.002 rad", "nearest is frames[1] (view 7)", "b.f32",
                                "0.005", "session.json"})
      EXPECT_NE(text.find(fragment), std::string::npos) << fragment << " in: " << text;
   const gaze_pose_t turned = pose_about(0.3, 1, 0.2, 2.0 + 0.01, kPoseB.position);
   EXPECT_EQ(capture(*instance, turned, sink, &text), GAZE_ERROR_NOT_FOUND);
   EXPECT_NE(text.find("0.01 rad"), std::string::npos) << text;
   EXPECT_EQ(sink.depth_pushes, 1);

   // A wider angle tolerance accepts the turned pose; a zero one needs the exact pose.
   const auto loose = create({{"session", folder.str()}, {"angle_tolerance", 0.02}});
   EXPECT_EQ(capture(*loose, turned, sink), GAZE_OK);
   const auto exact = create({{"session", folder.str()}, {"position_tolerance", 0.0}, {"angle_tolerance", 0.0}});
   EXPECT_EQ(capture(*exact, kPoseA, sink), GAZE_OK);
   EXPECT_EQ(capture(*exact, near, sink), GAZE_ERROR_NOT_FOUND);
}

TEST_F(CameraReplayPlugin, ServesPngFramesToTheQuantum) {
   SessionFolder folder("png");
   std::vector<uint16_t> units(kSmall.width * kSmall.height);
   for (size_t i = 0; i < units.size(); ++i) units[i] = static_cast<uint16_t>(i * 1021 % 65536);
   units[0] = 0;
   units[1] = 65535;
   folder.write("a.png", grey_png(kSmall.width, kSmall.height, units));
   folder.write_index(index_of({{{"pose", pose_json(kPoseC)}, {"depth_png", "a.png"}, {"depth_scale", 0.0001}}}));
   const auto instance = create({{"session", folder.str()}});
   CopyingSink sink;
   ASSERT_EQ(capture(*instance, kPoseC, sink), GAZE_OK);
   ASSERT_EQ(sink.depth.size(), units.size());
   for (size_t i = 0; i < units.size(); ++i) EXPECT_EQ(sink.depth[i], static_cast<float>(units[i] * 0.0001)) << i;
   EXPECT_EQ(sink.depth[0], 0.0f);
   EXPECT_FLOAT_EQ(sink.depth[1], 6.5535f);
}

TEST_F(CameraReplayPlugin, ServesPcdFramesAsCloudsFromTheirViewpoint) {
   SessionFolder folder("pcd");
   io::PointCloudData cloud;
   cloud.xyz = {0.1f, 0.2f, 0.3f, -0.5f, 0.25f, 0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f};
   cloud.viewpoint = kPoseC;
   io::save_pcd(cloud, (folder.path() / "c.pcd").string());
   cloud.viewpoint = kPoseA;
   io::save_pcd(cloud, (folder.path() / "a.pcd").string(), io::PcdEncoding::ascii);
   folder.write_index(index_of({{{"pose", pose_json(kPoseC)}, {"cloud_pcd", "c.pcd"}},
                                {{"cloud_pcd", "a.pcd"}, {"view", 2}}}));  // the pose from VIEWPOINT
   const auto instance = create({{"session", folder.str()}});
   CopyingSink sink;
   ASSERT_EQ(capture(*instance, kPoseC, sink), GAZE_OK);
   ASSERT_EQ(capture(*instance, kPoseA, sink), GAZE_OK);
   EXPECT_EQ(sink.cloud_pushes, 2);
   EXPECT_EQ(sink.depth_pushes, 0);
   ASSERT_EQ(sink.points.size(), 9u);
   EXPECT_TRUE(bit_equal({sink.points.begin(), sink.points.begin() + 6}, {cloud.xyz.begin(), cloud.xyz.begin() + 6}));
   EXPECT_TRUE(std::isnan(sink.points[6]));  // sensor data: kept, the host drops and counts it
   EXPECT_EQ(sink.origin.x, kPoseA.position.x);
   EXPECT_EQ(sink.origin.z, kPoseA.position.z);
}

TEST_F(CameraReplayPlugin, WithoutASessionItHasTheCarmineIntrinsicsAndNoFrames) {
   const auto instance = create(json::object());
   gaze_intrinsics_t k{};
   ASSERT_EQ(camera(*instance).get_intrinsics(&instance->component(), &k, nullptr), GAZE_OK);
   EXPECT_EQ(k.width, 640u);
   EXPECT_EQ(k.fx, 583.0);
   CopyingSink sink;
   std::string text;
   EXPECT_EQ(capture(*instance, kPoseA, sink, &text), GAZE_ERROR_NOT_FOUND);
   EXPECT_NE(text.find("the session has no frames"), std::string::npos) << text;
}

TEST_F(CameraReplayPlugin, RefusesBadPosesAndSinks) {
   SessionFolder folder("arguments");
   folder.write("a.f32", raw_depth(pattern(0.5f)));
   folder.write_index(index_of({raw_frame(kPoseA, "a.f32", 0)}));
   const auto instance = create({{"session", folder.str()}});
   CopyingSink sink;
   std::string text;
   gaze_pose_t nan_pose = kPoseA;
   nan_pose.position.y = std::numeric_limits<double>::quiet_NaN();
   EXPECT_EQ(capture(*instance, nan_pose, sink, &text), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(text.find("camera_pose.position.y"), std::string::npos) << text;
   gaze_pose_t long_q = kPoseA;
   long_q.orientation.w += 0.1;
   EXPECT_EQ(capture(*instance, long_q, sink, &text), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(text.find("camera_pose.orientation"), std::string::npos) << text;
   const gaze_frame_sink_t no_depth = {&sink, nullptr, nullptr};
   char buffer[256] = {0};
   gaze_message_t message = {buffer, sizeof buffer};
   EXPECT_EQ(camera(*instance).capture(&instance->component(), &kPoseA, 1, &no_depth, &message), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(std::string(buffer).find("push_depth"), std::string::npos) << buffer;
   const gaze_frame_sink_t refusing = {&sink, [](const gaze_frame_sink_t *, const gaze_depth_frame_t *) -> gaze_status_t { return GAZE_ERROR_STATE; },
                                       nullptr};
   EXPECT_EQ(camera(*instance).capture(&instance->component(), &kPoseA, 1, &refusing, &message), GAZE_ERROR_STATE);
   EXPECT_NE(std::string(buffer).find("sink refused"), std::string::npos) << buffer;
}

TEST_F(CameraReplayPlugin, RefusesEveryMalformedSessionNamingTheFileAndTheKey) {
   SessionFolder folder("bad");
   const std::vector<uint16_t> units(kSmall.width * kSmall.height, 700);
   const std::string good_png = grey_png(kSmall.width, kSmall.height, units);
   folder.write("good.png", good_png);
   folder.write("good.f32", raw_depth(pattern(0.5f)));
   folder.write("eight.png", grey_png(kSmall.width, kSmall.height, units, 8));
   folder.write("small.png", grey_png(4, 6, std::vector<uint16_t>(24, 1)));
   folder.write("cut.png", good_png.substr(0, good_png.size() - 20));
   std::string bad_crc = good_png;
   bad_crc[30] ^= 0x40;  // a byte of IHDR's CRC (8 signature + 4 length + 4 type + 13 data bytes before it)
   folder.write("crc.png", bad_crc);
   std::string bad_data = good_png;
   bad_data[bad_data.size() - 17] ^= 0x40;  // the last byte of the zlib stream in IDAT: its Adler-32
   folder.write("adler.png", bad_data);
   folder.write("text.png", "P2 8 6 255\n");
   folder.write("empty.png", "");
   folder.write("cut.f32", raw_depth(pattern(0.5f)).substr(0, 100));
   std::vector<float> negative = pattern(0.5f);
   negative[13] = -0.25f;
   folder.write("negative.f32", raw_depth(negative));
   folder.write("bad.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n");
   io::PointCloudData cloud;
   cloud.xyz = {0.1f, 0.2f, 0.3f};
   cloud.viewpoint = kPoseB;
   io::save_pcd(cloud, (folder.path() / "b.pcd").string());

   const json png = {{"pose", pose_json(kPoseA)}, {"depth_scale", 0.001}};
   const auto with = [](json frame, const char *key, const json &value) {
      frame[key] = value;
      return frame;
   };
   json nan_position = raw_frame(kPoseA, "good.f32", 0);
   nan_position["pose"]["position"][1] = nullptr;
   json long_q = raw_frame(kPoseA, "good.f32", 0);
   long_q["pose"]["orientation"] = {0.5, 0.5, 0.5, 0.6};
   json bad_fx = index_of({raw_frame(kPoseA, "good.f32", 0)});
   bad_fx["intrinsics"]["fx"] = 0;
   json unknown_top = index_of(std::vector<json>{});
   unknown_top["colour"] = "red";
   json wrong_format = index_of(std::vector<json>{});
   wrong_format["format"] = "gaze.session/2";
   json wide = index_of(std::vector<json>{});
   wide["intrinsics"]["width"] = 100000;

   struct Case {
      json index;
      gaze_status_t status;
      std::vector<const char *> fragments;
   };
   const std::vector<Case> cases = {
      {index_of({with(png, "depth_png", "missing.png")}), GAZE_ERROR_NOT_FOUND, {"frames[0].depth_png", "missing.png", "no such file"}},
      {index_of({with(png, "depth_png", "eight.png")}), GAZE_ERROR_IO, {"frames[0].depth_png", "eight.png", "bit depth 8"}},
      {index_of({with(png, "depth_png", "small.png")}), GAZE_ERROR_IO, {"small.png", "4 x 6", "8 x 6"}},
      {index_of({with(png, "depth_png", "cut.png")}), GAZE_ERROR_IO, {"cut.png", "truncated"}},
      {index_of({with(png, "depth_png", "crc.png")}), GAZE_ERROR_IO, {"crc.png", "IHDR: CRC error"}},
      {index_of({with(png, "depth_png", "adler.png")}), GAZE_ERROR_IO, {"adler.png", "incorrect data check"}},
      {index_of({with(png, "depth_png", "text.png")}), GAZE_ERROR_IO, {"text.png", "not a PNG"}},
      {index_of({with(png, "depth_png", "empty.png")}), GAZE_ERROR_IO, {"empty.png", "empty file"}},
      {index_of({with(with(png, "depth_png", "good.png"), "depth_scale", -1)}), GAZE_ERROR_IO, {"frames[0].depth_scale", "positive"}},
      {index_of({with(png, "depth_raw", "good.f32")}), GAZE_ERROR_IO, {"frames[0].depth_scale", "depth_png frames only"}},
      {index_of({{{"pose", pose_json(kPoseA)}, {"depth_png", "good.png"}}}), GAZE_ERROR_IO, {"frames[0].depth_scale", "missing"}},
      {index_of({raw_frame(kPoseA, "cut.f32", 0)}), GAZE_ERROR_IO, {"frames[0].depth_raw", "cut.f32", "100 bytes", "192", "truncated"}},
      {index_of({raw_frame(kPoseA, "negative.f32", 0)}), GAZE_ERROR_IO, {"negative.f32", "row 1, column 5", "-0.25"}},
      {index_of({raw_frame(kPoseA, "good.f32", 0), with(raw_frame(kPoseB, "good.f32", 1), "depth_png", "good.png")}),
       GAZE_ERROR_IO, {"frames[1]", "exactly one of depth_png, depth_raw, cloud_pcd (has 2)"}},
      {index_of({{{"pose", pose_json(kPoseA)}}}), GAZE_ERROR_IO, {"frames[0]", "exactly one", "has 0"}},
      {index_of({{{"depth_raw", "good.f32"}}}), GAZE_ERROR_IO, {"frames[0].pose", "missing"}},
      {index_of({nan_position}), GAZE_ERROR_IO, {"frames[0].pose.position[1]", "expected a number, got null"}},
      {index_of({long_q}), GAZE_ERROR_IO, {"frames[0].pose.orientation", "unit quaternion"}},
      {index_of({with(raw_frame(kPoseA, "good.f32", 0), "colour", 1)}), GAZE_ERROR_IO, {"frames[0].colour", "unknown key"}},
      {index_of({with(raw_frame(kPoseA, "good.f32", 0), "view", -1)}), GAZE_ERROR_IO, {"frames[0].view"}},
      {unknown_top, GAZE_ERROR_IO, {"session.json", "colour", "unknown key"}},
      {wrong_format, GAZE_ERROR_IO, {"format", "gaze.session/2"}},
      {bad_fx, GAZE_ERROR_IO, {"intrinsics.fx", "positive"}},
      {wide, GAZE_ERROR_IO, {"intrinsics.width", "16384"}},
      {index_of({{{"cloud_pcd", "bad.pcd"}}}), GAZE_ERROR_IO, {"frames[0].cloud_pcd", "bad.pcd", "WIDTH 2 x HEIGHT 1"}},
      {index_of({{{"pose", pose_json(kPoseA)}, {"cloud_pcd", "b.pcd"}}}), GAZE_ERROR_IO, {"frames[0].cloud_pcd", "VIEWPOINT"}},
   };
   for (const Case &c : cases) {
      SCOPED_TRACE(c.index.dump());
      folder.write_index(c.index);
      try {
         create({{"session", folder.str()}});
         ADD_FAILURE() << "accepted";
      } catch (const Error &e) {
         EXPECT_EQ(e.status(), c.status) << e.what();
         for (const char *fragment : c.fragments) EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << fragment << " in: " << e.what();
      }
   }
   folder.write("session.json", "{\"format\": \"gaze.session/1\", ");
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_IO, {"session.json", "not valid JSON"}, [&] { create({{"session", folder.str()}}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_FOUND, {"config key \"session\"", "/nonexistent/gaze/session.json", "no such file"},
                                  [&] { create({{"session", "/nonexistent/gaze/session.json"}}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"session"}, [&] { create({{"session", 3}}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"angle_tolerance"}, [&] { create({{"angle_tolerance", 4.0}}); }));
}

TEST(ReplayPoseDistance, MeasuresTranslationAndTheRotationAngle) {
   const camera_replay::PoseDistance same = camera_replay::pose_distance(kPoseB, kPoseB);
   EXPECT_EQ(same.position, 0.0);
   EXPECT_LT(same.angle, 1e-12);
   gaze_pose_t flipped = kPoseB;  // -q is the same rotation
   flipped.orientation = {-kPoseB.orientation.x, -kPoseB.orientation.y, -kPoseB.orientation.z, -kPoseB.orientation.w};
   EXPECT_LT(camera_replay::pose_distance(kPoseB, flipped).angle, 1e-12);
   const gaze_pose_t turned = pose_about(0.3, 1, 0.2, 2.0 + 1e-6, {-0.2, 0.4, 0.503});
   const camera_replay::PoseDistance d = camera_replay::pose_distance(kPoseB, turned);
   EXPECT_NEAR(d.position, 0.003, 1e-12);
   EXPECT_NEAR(d.angle, 1e-6, 1e-12);
   EXPECT_NEAR(camera_replay::pose_distance(pose_about(0, 0, 1, 0, {}), pose_about(0, 0, 1, 3.0, {})).angle, 3.0, 1e-12);
}

} // namespace
} // namespace gaze
