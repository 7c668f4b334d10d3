#pragma once
/// @file cloud.hpp
/// @brief The object cloud Γ a grasp synthesizer plans on, copied out of the query or the host's
/// world (gaze.host.world/1 object_cloud), so the synthesizer owns it for the whole plan.
///
///   void plan(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) override {
///      const gaze::sdk::CloudCopy cloud = gaze::sdk::query_cloud(*this, query);
///      if (cloud.empty()) return;  // no grasp on an empty cloud: a normal result
///      ...
///   }

#include <gaze/sdk/plugin.hpp>

#include <cmath>
#include <cstring>
#include <vector>

namespace gaze::sdk {

/// @brief Γ with every array packed: 3 floats a point for positions and normals, 5 for curvatures
/// (k1 ≥ k2, then the k1 direction). Non-finite points of the source are dropped.
struct CloudCopy {
   std::vector<float> positions;
   std::vector<float> normals;     ///< empty when the source had none
   std::vector<float> curvatures;  ///< empty when the source had none
   gaze_vec3_t sensor_origin{};

   size_t size() const noexcept { return positions.size() / 3; }
   bool empty() const noexcept { return positions.empty(); }
   bool has_normals() const noexcept { return !normals.empty(); }
   bool has_curvatures() const noexcept { return !curvatures.empty(); }
};

/// @brief Copies `cloud` (its stride applies to positions, normals and curvatures alike, types.h).
inline CloudCopy copy_cloud(const gaze_cloud_t &cloud) {
   CloudCopy out;
   out.sensor_origin = cloud.sensor_origin;
   if (cloud.count > 0 && !cloud.positions) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "cloud: positions is NULL with a count");
   const size_t stride = cloud.stride ? static_cast<size_t>(cloud.stride) : 3 * sizeof(float);
   if (stride < 3 * sizeof(float)) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "cloud: stride is below 3 floats");
   const auto at = [stride](const float *base, uint64_t i) {
      return reinterpret_cast<const float *>(reinterpret_cast<const char *>(base) + i * stride);
   };
   out.positions.reserve(3 * cloud.count);
   if (cloud.normals) out.normals.reserve(3 * cloud.count);
   if (cloud.curvatures) out.curvatures.reserve(5 * cloud.count);
   for (uint64_t i = 0; i < cloud.count; ++i) {
      const float *p = at(cloud.positions, i);
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) continue;
      out.positions.insert(out.positions.end(), p, p + 3);
      if (cloud.normals) out.normals.insert(out.normals.end(), at(cloud.normals, i), at(cloud.normals, i) + 3);
      if (cloud.curvatures) out.curvatures.insert(out.curvatures.end(), at(cloud.curvatures, i), at(cloud.curvatures, i) + 5);
   }
   return out;
}

/// @brief Γ for `query`: `query.cloud` when set, else the object cloud of `query.world` through
/// the host. @throws Error GAZE_ERROR_NOT_AVAILABLE when the query has neither or the host offers
/// no world queries.
inline CloudCopy query_cloud(const Component &component, const gaze_grasp_query_t &query) {
   if (query.cloud) return copy_cloud(*query.cloud);
   const gaze_host_world_t *world = component.world_service();
   if (!query.world) throw Error(GAZE_ERROR_NOT_AVAILABLE, "the query carries neither a cloud nor a world");
   if (!world || !world->object_cloud)
      throw Error(GAZE_ERROR_NOT_AVAILABLE, "the host offers no gaze.host.world/1 object_cloud query");
   CloudCopy out;
   struct Context {
      CloudCopy *out;
   } context{&out};
   const gaze_cloud_sink_t sink{&context, [](const gaze_cloud_sink_t *s, const gaze_cloud_t *cloud) noexcept -> gaze_status_t {
                                   try {
                                      *static_cast<Context *>(s->context)->out = copy_cloud(*cloud);
                                      return GAZE_OK;
                                   } catch (const Error &e) {
                                      return e.status();
                                   } catch (...) {
                                      return GAZE_ERROR_OUT_OF_MEMORY;
                                   }
                                }};
   call_host("object_cloud", [&](gaze_message_t *message) {
      return world->object_cloud(component.host(), query.world, &sink, message);
   });
   return out;
}

} // namespace gaze::sdk
