#include "core/plugin/host_services.h"

#include "core/common/message.h"

#include <gaze/host/log.h>
#include <gaze/host/world.h>

#include <cstring>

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

// The world model is not part of this host yet: every query says so instead of guessing.
const char *const kNoWorld = "the world model is not available in this gaze host";

gaze_status_t no_world_info(const gaze_host_t *, const gaze_world_ref_t *, gaze_world_info_t *, gaze_message_t *m) {
   write_message(m, kNoWorld);
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_visible_set(const gaze_host_t *, const gaze_world_ref_t *, const gaze_visibility_query_t *,
                             const gaze_voxel_sink_t *, gaze_visibility_summary_t *, gaze_message_t *m) {
   write_message(m, kNoWorld);
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_occupancy(const gaze_host_t *, const gaze_world_ref_t *, const gaze_vec3_t *, uint64_t, float *,
                           gaze_voxel_class_t *, gaze_message_t *m) {
   write_message(m, kNoWorld);
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_object_cloud(const gaze_host_t *, const gaze_world_ref_t *, const gaze_cloud_sink_t *,
                              gaze_message_t *m) {
   write_message(m, kNoWorld);
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_hand_info(const gaze_host_t *, gaze_hand_info_t *, gaze_message_t *m) {
   write_message(m, "the hand model is not available in this gaze host");
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_hand_primitives(const gaze_host_t *, const gaze_pose_t *, const double *, uint32_t,
                                 const gaze_primitive_sink_t *, gaze_message_t *m) {
   write_message(m, "the hand model is not available in this gaze host");
   return GAZE_ERROR_NOT_AVAILABLE;
}
gaze_status_t no_swept_volume(const gaze_host_t *, const gaze_world_ref_t *, const gaze_swept_volume_query_t *,
                              const gaze_voxel_sink_t *, gaze_collision_estimate_t *, gaze_message_t *m) {
   write_message(m, kNoWorld);
   return GAZE_ERROR_NOT_AVAILABLE;
}

const gaze_host_world_t kWorld = {no_world_info, no_visible_set,     no_occupancy,   no_object_cloud,
                                  no_hand_info,  no_hand_primitives, no_swept_volume};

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
