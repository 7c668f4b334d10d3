#include "core/plugin/host_services.h"

#include "core/common/error.h"
#include "core/common/message.h"
#include "core/world/world.h"

#include <gaze/host/log.h>
#include <gaze/host/world.h>

#include <cstring>
#include <new>
#include <string>
#include <vector>

namespace gaze {

namespace {

const char *const kHostVersion = GAZE_VERSION_STRING;

void host_log(const gaze_host_t *host, gaze_log_severity_t severity, const char *message) {
   if (!host || !host->host_data) return;
   try {
      const auto *data = static_cast<const HostInstanceData *>(host->host_data);
      data->logger->log(severity, data->source, message ? message : "(null message)");
   } catch (...) {
      // Logging never fails the caller.
   }
}

const gaze_host_log_t kLog = {host_log};

/// Runs a world query for a plugin: every failure becomes a status and a message, never an exception.
template <class Body>
gaze_status_t serve(gaze_message_t *message, Body &&body) noexcept {
   try {
      body();
      return GAZE_OK;
   } catch (const Error &e) {
      write_message(message, e.what());
      return e.status();
   } catch (const std::bad_alloc &) {
      write_message(message, "out of memory");
      return GAZE_ERROR_OUT_OF_MEMORY;
   } catch (const std::exception &e) {
      write_message(message, std::string("internal error: ") + e.what());
      return GAZE_ERROR_INTERNAL;
   } catch (...) {
      write_message(message, "internal error");
      return GAZE_ERROR_INTERNAL;
   }
}

const World &require_world(const gaze_world_ref_t *world) {
   if (!world) fail(GAZE_ERROR_NOT_AVAILABLE, "this query carries no world (world is NULL)");
   return *world_of(world);
}

template <class T>
void require_out(const T *pointer, const char *name) {
   if (!pointer) fail(GAZE_ERROR_INVALID_ARGUMENT, std::string(name) + " is NULL");
}

gaze_status_t world_info(const gaze_host_t *, const gaze_world_ref_t *world, gaze_world_info_t *info, gaze_message_t *m) {
   return serve(m, [&] {
      require_out(info, "info");
      *info = require_world(world).info();
   });
}
gaze_status_t world_visible_set(const gaze_host_t *, const gaze_world_ref_t *world, const gaze_visibility_query_t *query,
                                const gaze_voxel_sink_t *sink, gaze_visibility_summary_t *summaries, gaze_message_t *m) {
   return serve(m, [&] {
      require_out(query, "query");
      require_world(world).visible_set(*query, sink, summaries);
   });
}
gaze_status_t world_occupancy(const gaze_host_t *, const gaze_world_ref_t *world, const gaze_vec3_t *points, uint64_t count,
                              float *log_odds, gaze_voxel_class_t *classes, gaze_message_t *m) {
   return serve(m, [&] { require_world(world).occupancy(points, count, log_odds, classes); });
}
gaze_status_t world_object_cloud(const gaze_host_t *, const gaze_world_ref_t *world, const gaze_cloud_sink_t *sink,
                                 gaze_message_t *m) {
   return serve(m, [&] {
      if (!sink || !sink->push) fail(GAZE_ERROR_INVALID_ARGUMENT, "sink is NULL or has no push function");
      const gaze_cloud_t cloud = require_world(world).object_cloud().as_cloud();
      const gaze_status_t status = sink->push(sink, &cloud);
      if (status != GAZE_OK) fail(known_error(status), "the cloud sink refused Γ");
   });
}
gaze_status_t world_hand_info(const gaze_host_t *, const gaze_world_ref_t *world, gaze_hand_info_t *info,
                              gaze_message_t *m) {
   return serve(m, [&] {
      require_out(info, "info");
      *info = require_world(world).hand_info();
   });
}
gaze_status_t world_hand_primitives(const gaze_host_t *, const gaze_world_ref_t *world, const gaze_pose_t *wrist,
                                    const double *joints, uint32_t joint_count, const gaze_primitive_sink_t *sink,
                                    gaze_message_t *m) {
   return serve(m, [&] {
      require_out(wrist, "wrist");
      if (!sink || !sink->push) fail(GAZE_ERROR_INVALID_ARGUMENT, "sink is NULL or has no push function");
      const std::vector<gaze_primitive_t> primitives = require_world(world).hand_primitives(*wrist, joints, joint_count);
      const gaze_status_t status = sink->push(sink, primitives.data(), static_cast<uint32_t>(primitives.size()));
      if (status != GAZE_OK) fail(known_error(status), "the primitive sink refused the hand's primitives");
   });
}
gaze_status_t world_swept_volume(const gaze_host_t *, const gaze_world_ref_t *world, const gaze_swept_volume_query_t *query,
                                 const gaze_voxel_sink_t *sink, gaze_collision_estimate_t *estimate, gaze_message_t *m) {
   return serve(m, [&] {
      require_out(query, "query");
      const SweptVolume result = require_world(world).swept_volume(*query, sink);
      if (estimate) *estimate = result.estimate();
   });
}

const gaze_host_world_t kWorld = {world_info,      world_visible_set,     world_occupancy,   world_object_cloud,
                                  world_hand_info, world_hand_primitives, world_swept_volume};

const void *get_extension(const gaze_host_t *, const char *id) { return host_extension(id); }

} // namespace

const void *host_extension(const char *id) noexcept {
   if (!id) return nullptr;
   if (std::strcmp(id, GAZE_HOST_LOG_ID) == 0) return &kLog;
   if (std::strcmp(id, GAZE_HOST_WORLD_ID) == 0) return &kWorld;
   return nullptr;
}

gaze_host_t make_host_table(HostInstanceData *data) noexcept {
   gaze_host_t host = {GAZE_ABI_VERSION_INIT, data, "gaze", "gaze", kHostVersion, get_extension};
   return host;
}

} // namespace gaze
