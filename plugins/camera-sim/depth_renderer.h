#pragma once
/// @file depth_renderer.h
/// @brief Ray-casts the exact depth image of a scene (Embree 3, 8-ray packets, rows in parallel).
///
/// No sensor effect is applied here: the noise model (noise_model.h) turns a RenderedImage into
/// what the camera reports. Embree stays inside depth_renderer.cpp.

#include "plugins/camera-sim/scene.h"

#include <gaze/types.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace gaze::camera_sim {

/// @brief Bits of RenderedImage::flags.
enum SurfaceFlag : uint8_t {
   kSurfaceTransparent = 1, ///< the first surface along the pixel's ray is transparent material
   kSurfaceShadowed = 2,    ///< the first opaque surface along the ray is not lit by the IR projector
};

struct RenderOptions {
   /// Cast, from the first opaque surface of each pixel, a ray to the IR projector and flag the pixel
   /// kSurfaceShadowed when opaque geometry blocks it or the surface faces away from the projector.
   bool projector_shadows = true;
   double projector_baseline = 0.075; ///< the projector sits at +baseline along the camera's x axis (m)
   /// Where the first surface is transparent, also find the first opaque surface behind it.
   bool surfaces_behind_transparent = true;
};

/// @brief One frame before sensor effects; pixel i = row · width + col, rays through pixel centres.
struct RenderedImage {
   uint32_t width = 0, height = 0;
   /// First surface of any material: z of the hit along the optical axis (m), 0 where the ray hits nothing.
   std::vector<float> depth;
   /// 3 per pixel: that surface's geometric normal (Embree's Ng) normalised, turned to face the ray,
   /// in the optical frame (z forward, x right, y down); 0 0 0 where nothing is hit.
   std::vector<float> normal;
   /// Where the first surface is transparent: the first opaque surface behind it (depth, normal as
   /// above; 0 when there is none or surfaces_behind_transparent is off). Elsewhere 0.
   std::vector<float> behind_depth;
   std::vector<float> behind_normal;
   std::vector<uint8_t> flags; ///< SurfaceFlag bits
};

/// @brief An Embree scene (RTC_SCENE_FLAG_ROBUST, high build quality) of the table and the posed
/// meshes, built once. render() is const and safe to call from several threads at once.
class DepthRenderer {
public:
   /// Throws std::runtime_error when Embree refuses the device or the scene.
   explicit DepthRenderer(const SceneDescription &scene);
   ~DepthRenderer();
   DepthRenderer(const DepthRenderer &) = delete;
   DepthRenderer &operator=(const DepthRenderer &) = delete;

   /// @brief Renders the view from `camera_pose` (optical frame → world; unit quaternion) with
   /// `intrinsics` into `out` (resized; buffers reused). Packets of 8 neighbouring pixels of a row
   /// (rtcIntersect8, rtcOccluded8), rows in parallel with oneTBB; the result is the same for any
   /// thread count.
   void render(const gaze_pose_t &camera_pose, const gaze_intrinsics_t &intrinsics, const RenderOptions &options,
               RenderedImage &out) const;

   /// @brief The first-surface depths only, one rtcIntersect1 per pixel on the calling thread: the
   /// benchmark's baseline and the tests' reference for the packets.
   void render_single_rays(const gaze_pose_t &camera_pose, const gaze_intrinsics_t &intrinsics,
                           std::vector<float> &depth) const;

   size_t triangle_count() const noexcept;
   size_t geometry_count() const noexcept;

private:
   struct Impl;
   std::unique_ptr<Impl> impl_;
};

} // namespace gaze::camera_sim
