// The ray caster of the simulated depth camera. Every Embree call of gaze.camera.sim lives here.
//
// One render: for each row (a oneTBB task), packets of 8 neighbouring pixels. Packet 1 finds the
// first surface of any material (rtcIntersect8, all geometry masks); where that surface is
// transparent, packet 2 repeats the rays against opaque geometry only (mask kOpaqueMask); packet 3
// casts, from the first opaque surface of each pixel, an occlusion ray to the IR projector
// (rtcOccluded8, opaque geometry). Each task keeps its rays, contexts and hits on its own stack and
// writes only its own row, so the image is the same whatever the thread count.
#include "plugins/camera-sim/depth_renderer.h"

#include "plugins/camera-sim/pose_math.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace gaze::camera_sim {

namespace {

constexpr unsigned kOpaqueMask = 1u;
constexpr unsigned kTransparentMask = 2u;
constexpr unsigned kAllMasks = 0xFFFFFFFFu;
constexpr int kLanes = 8;
/// Shadow rays start this far off the surface, along its normal (m): clear of the surface's own
/// rounding at any incidence, far below the sensor's resolution.
constexpr float kShadowOffset = 1e-4f;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

/// The camera of one render, in float for the ray set-up.
struct Camera {
   float origin[3];
   float r[9];         // optical frame → world, row-major
   float projector[3]; // origin + baseline · (camera x axis)
   uint32_t width, height;
   double fx, fy, cx, cy;

   Camera(const gaze_pose_t &pose, const gaze_intrinsics_t &k, double baseline)
       : width(k.width), height(k.height), fx(k.fx), fy(k.fy), cx(k.cx), cy(k.cy) {
      const Rotation rot = rotation_of(pose.orientation);
      for (int i = 0; i < 9; ++i) r[i] = static_cast<float>(rot[i]);
      const double p[3] = {pose.position.x, pose.position.y, pose.position.z};
      for (int i = 0; i < 3; ++i) {
         origin[i] = static_cast<float>(p[i]);
         projector[i] = static_cast<float>(p[i] + baseline * rot[3 * i]);
      }
   }

   /// World direction of the ray through pixel (col, row): R · ((col − cx)/fx, (row − cy)/fy, 1), so
   /// that the hit distance t along it is the depth z of the hit.
   void direction(uint32_t col, uint32_t row, float d[3]) const {
      const float x = static_cast<float>((col - cx) / fx), y = static_cast<float>((row - cy) / fy);
      for (int i = 0; i < 3; ++i) d[i] = r[3 * i] * x + r[3 * i + 1] * y + r[3 * i + 2];
   }

   /// Rᵀ · n: a world vector in the optical frame.
   void to_optical(const float n[3], float *out) const {
      for (int i = 0; i < 3; ++i) out[i] = r[i] * n[0] + r[3 + i] * n[1] + r[6 + i] * n[2];
   }
};

void set_ray(RTCRay8 &ray, int lane, const float org[3], const float dir[3], float tnear, float tfar, unsigned mask) {
   ray.org_x[lane] = org[0];
   ray.org_y[lane] = org[1];
   ray.org_z[lane] = org[2];
   ray.dir_x[lane] = dir[0];
   ray.dir_y[lane] = dir[1];
   ray.dir_z[lane] = dir[2];
   ray.tnear[lane] = tnear;
   ray.tfar[lane] = tfar;
   ray.time[lane] = 0.0f;
   ray.mask[lane] = mask;
   ray.id[lane] = static_cast<unsigned>(lane);
   ray.flags[lane] = 0;
}

void reset_hit(RTCHit8 &hit, int lane) {
   hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
   hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
   hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

/// The unit geometric normal of lane `lane`'s hit, turned against the ray direction `dir`.
void facing_normal(const RTCHit8 &hit, int lane, const float dir[3], float n[3]) {
   n[0] = hit.Ng_x[lane];
   n[1] = hit.Ng_y[lane];
   n[2] = hit.Ng_z[lane];
   const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
   const float sign = (n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2]) > 0 ? -1.0f : 1.0f;
   const float scale = length > 0 ? sign / length : 0.0f;
   for (int i = 0; i < 3; ++i) n[i] *= scale;
}

} // namespace

struct DepthRenderer::Impl {
   RTCDevice device = nullptr;
   RTCScene scene = nullptr;
   std::vector<uint8_t> transparent; // by geometry id
   size_t triangles = 0;
   std::mutex error_mutex;
   std::string first_error;

   ~Impl() {
      if (scene) rtcReleaseScene(scene);
      if (device) rtcReleaseDevice(device);
   }

   static void on_error(void *user, RTCError code, const char *text) {
      auto *self = static_cast<Impl *>(user);
      std::lock_guard<std::mutex> lock(self->error_mutex);
      if (self->first_error.empty())
         self->first_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (text ? text : "");
   }

   void check(const char *what) {
      const RTCError code = rtcGetDeviceError(device);
      std::lock_guard<std::mutex> lock(error_mutex);
      if (code != RTC_ERROR_NONE || !first_error.empty())
         throw std::runtime_error(std::string("depth renderer: ") + what + " failed: " +
                                  (first_error.empty() ? "Embree error " + std::to_string(static_cast<int>(code)) : first_error));
   }

   void add_mesh(const TriangleMesh &mesh, bool is_transparent) {
      if (mesh.triangles.empty()) return;
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      if (!g) check("rtcNewGeometry");
      auto *v = static_cast<float *>(
         rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertex_count()));
      auto *t = static_cast<unsigned *>(
         rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangle_count()));
      if (!v || !t) {
         rtcReleaseGeometry(g);
         check("rtcSetNewGeometryBuffer");
         throw std::runtime_error("depth renderer: Embree gave no geometry buffer");
      }
      std::copy(mesh.vertices.begin(), mesh.vertices.end(), v);
      std::copy(mesh.triangles.begin(), mesh.triangles.end(), t);
      rtcSetGeometryMask(g, is_transparent ? kTransparentMask : kOpaqueMask);
      rtcCommitGeometry(g);
      const unsigned id = rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
      check("adding a mesh");
      if (transparent.size() <= id) transparent.resize(id + 1, 0);
      transparent[id] = is_transparent ? 1 : 0;
      triangles += mesh.triangle_count();
   }

   void render_row(const Camera &cam, const RenderOptions &options, uint32_t row, RenderedImage &out) const;
};

DepthRenderer::DepthRenderer(const SceneDescription &description) : impl_(std::make_unique<Impl>()) {
   Impl &m = *impl_;
   m.device = rtcNewDevice(nullptr);
   if (!m.device)
      throw std::runtime_error("depth renderer: rtcNewDevice failed (Embree error " +
                               std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
   rtcSetDeviceErrorFunction(m.device, &Impl::on_error, &m);
   m.scene = rtcNewScene(m.device);
   if (!m.scene) m.check("rtcNewScene");
   rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
   rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
   if (description.table.enabled) m.add_mesh(table_mesh(description.table), false);
   for (const SceneMesh &mesh : description.meshes) m.add_mesh(transformed(mesh.mesh, mesh.pose), mesh.transparent);
   rtcCommitScene(m.scene);
   m.check("rtcCommitScene");
}

DepthRenderer::~DepthRenderer() = default;

size_t DepthRenderer::triangle_count() const noexcept { return impl_->triangles; }
size_t DepthRenderer::geometry_count() const noexcept { return impl_->transparent.size(); }

void DepthRenderer::Impl::render_row(const Camera &cam, const RenderOptions &options, uint32_t row,
                                     RenderedImage &out) const {
   RTCIntersectContext context;
   rtcInitIntersectContext(&context);
   context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
   const uint32_t w = cam.width;
   for (uint32_t c0 = 0; c0 < w; c0 += kLanes) {
      alignas(32) int valid[kLanes];
      alignas(32) int second[kLanes];
      RTCRayHit8 rays;
      float dir[kLanes][3];
      float normal_world[kLanes][3];
      bool any_transparent = false;

      // 1. The first surface, any material.
      for (int k = 0; k < kLanes; ++k) {
         valid[k] = c0 + k < w ? -1 : 0;
         cam.direction(valid[k] ? c0 + k : c0, row, dir[k]);
         set_ray(rays.ray, k, cam.origin, dir[k], 0.0f, kInfinity, kAllMasks);
         reset_hit(rays.hit, k);
      }
      rtcIntersect8(valid, scene, &context, &rays);
      float surface_z[kLanes];  // the first opaque surface's depth, 0 when none
      for (int k = 0; k < kLanes; ++k) {
         second[k] = 0;
         surface_z[k] = 0.0f;
         if (!valid[k]) continue;
         const size_t i = static_cast<size_t>(row) * w + c0 + k;
         const unsigned id = rays.hit.geomID[k];
         if (id == RTC_INVALID_GEOMETRY_ID) continue;
         facing_normal(rays.hit, k, dir[k], normal_world[k]);
         out.depth[i] = rays.ray.tfar[k];
         cam.to_optical(normal_world[k], &out.normal[3 * i]);
         if (id < transparent.size() && transparent[id]) {
            out.flags[i] |= kSurfaceTransparent;
            second[k] = options.surfaces_behind_transparent ? -1 : 0;
            any_transparent = any_transparent || second[k];
         } else {
            surface_z[k] = rays.ray.tfar[k];
         }
      }

      // 2. Behind a transparent first surface: the same rays against opaque geometry only.
      if (any_transparent) {
         for (int k = 0; k < kLanes; ++k) {
            set_ray(rays.ray, k, cam.origin, dir[k], 0.0f, kInfinity, kOpaqueMask);
            reset_hit(rays.hit, k);
         }
         rtcIntersect8(second, scene, &context, &rays);
         for (int k = 0; k < kLanes; ++k) {
            if (!second[k] || rays.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
            const size_t i = static_cast<size_t>(row) * w + c0 + k;
            facing_normal(rays.hit, k, dir[k], normal_world[k]);
            out.behind_depth[i] = rays.ray.tfar[k];
            cam.to_optical(normal_world[k], &out.behind_normal[3 * i]);
            surface_z[k] = rays.ray.tfar[k];
         }
      }

      // 3. Is the first opaque surface lit by the projector?
      if (!options.projector_shadows) continue;
      alignas(32) int shadow[kLanes];
      bool any_shadow_ray = false;
      for (int k = 0; k < kLanes; ++k) {
         shadow[k] = 0;
         if (surface_z[k] <= 0) continue;
         const size_t i = static_cast<size_t>(row) * w + c0 + k;
         const float *n = normal_world[k];
         float start[3], to_projector[3];
         for (int a = 0; a < 3; ++a) start[a] = cam.origin[a] + surface_z[k] * dir[k][a];
         const float facing = n[0] * (cam.projector[0] - start[0]) + n[1] * (cam.projector[1] - start[1]) +
                              n[2] * (cam.projector[2] - start[2]);
         if (!(facing > 0)) {  // the projector sees the surface edge-on or from behind
            out.flags[i] |= kSurfaceShadowed;
            continue;
         }
         for (int a = 0; a < 3; ++a) {
            start[a] += kShadowOffset * n[a];
            to_projector[a] = cam.projector[a] - start[a];
         }
         set_ray(rays.ray, k, start, to_projector, 0.0f, 1.0f, kOpaqueMask);
         shadow[k] = -1;
         any_shadow_ray = true;
      }
      if (!any_shadow_ray) continue;
      rtcOccluded8(shadow, scene, &context, &rays.ray);
      for (int k = 0; k < kLanes; ++k)
         if (shadow[k] && rays.ray.tfar[k] < 0.0f) out.flags[static_cast<size_t>(row) * w + c0 + k] |= kSurfaceShadowed;
   }
}

void DepthRenderer::render(const gaze_pose_t &camera_pose, const gaze_intrinsics_t &intrinsics,
                           const RenderOptions &options, RenderedImage &out) const {
   check_pose(camera_pose, "camera_pose");
   check_intrinsics(intrinsics);
   const Camera cam(camera_pose, intrinsics, options.projector_baseline);
   const size_t n = static_cast<size_t>(intrinsics.width) * intrinsics.height;
   out.width = intrinsics.width;
   out.height = intrinsics.height;
   out.depth.assign(n, 0.0f);
   out.normal.assign(3 * n, 0.0f);
   out.behind_depth.assign(n, 0.0f);
   out.behind_normal.assign(3 * n, 0.0f);
   out.flags.assign(n, 0);
   const Impl &m = *impl_;
   tbb::parallel_for(tbb::blocked_range<uint32_t>(0, intrinsics.height), [&](const tbb::blocked_range<uint32_t> &rows) {
      for (uint32_t row = rows.begin(); row != rows.end(); ++row) m.render_row(cam, options, row, out);
   });
}

void DepthRenderer::render_single_rays(const gaze_pose_t &camera_pose, const gaze_intrinsics_t &intrinsics,
                                       std::vector<float> &depth) const {
   check_pose(camera_pose, "camera_pose");
   check_intrinsics(intrinsics);
   const Camera cam(camera_pose, intrinsics, 0.0);
   depth.assign(static_cast<size_t>(intrinsics.width) * intrinsics.height, 0.0f);
   RTCIntersectContext context;
   rtcInitIntersectContext(&context);
   for (uint32_t row = 0; row < intrinsics.height; ++row)
      for (uint32_t col = 0; col < intrinsics.width; ++col) {
         float dir[3];
         cam.direction(col, row, dir);
         RTCRayHit rh;
         rh.ray.org_x = cam.origin[0];
         rh.ray.org_y = cam.origin[1];
         rh.ray.org_z = cam.origin[2];
         rh.ray.dir_x = dir[0];
         rh.ray.dir_y = dir[1];
         rh.ray.dir_z = dir[2];
         rh.ray.tnear = 0.0f;
         rh.ray.tfar = kInfinity;
         rh.ray.time = 0.0f;
         rh.ray.mask = kAllMasks;
         rh.ray.id = 0;
         rh.ray.flags = 0;
         rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
         rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
         rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
         rtcIntersect1(impl_->scene, &context, &rh);
         if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) depth[static_cast<size_t>(row) * intrinsics.width + col] = rh.ray.tfar;
      }
}

} // namespace gaze::camera_sim
