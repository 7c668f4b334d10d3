#pragma once
/// @file plugin.hpp
/// @brief Header-only C++ helper for writing gaze plugins: derive from a kind's base class, list the
/// classes in GAZE_SDK_PLUGIN(...), and the C tables, with noexcept trampolines, are generated.
///
/// @code
///   class MyUtility : public gaze::sdk::Utility {
///   public:
///      static const gaze_component_descriptor_t descriptor;
///      MyUtility(const gaze_host_t *host, const gaze::sdk::Config &config) : Utility(host) {}
///      void evaluate(const gaze_utility_query_t &query, double *scores) override { ... }
///   };
///   GAZE_SDK_PLUGIN(MyUtility)
/// @endcode
///
/// Every exception a component throws is caught at the boundary and returned as a status with its
/// message: gaze::sdk::Error carries its own status, any other exception becomes GAZE_ERROR_FAILED.

#include <gaze/gaze_plugin.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace gaze::sdk {

/// @brief The parsed config a component is created with (already checked by the host).
using Config = nlohmann::json;

/// @brief An exception that reaches the host as `status` with its message.
class Error : public std::runtime_error {
public:
   Error(gaze_status_t status, const std::string &message) : std::runtime_error(message), status_(status) {}
   gaze_status_t status() const noexcept { return status_; }

private:
   gaze_status_t status_;
};

/// @brief Copies `text` into the caller's message buffer, truncated; ignores a NULL buffer.
inline void write_message(gaze_message_t *message, const char *text) noexcept {
   if (!message || !message->text || message->capacity == 0) return;
   const size_t length = std::strlen(text);
   const size_t n = length < message->capacity - 1 ? length : message->capacity - 1;
   std::memcpy(message->text, text, n);
   message->text[n] = '\0';
}

/// @brief Calls a host service with a message buffer and throws Error(status, "<what>: <message>")
/// unless it returns GAZE_OK. `call` takes the gaze_message_t * to pass on.
template <class Call>
void call_host(const char *what, Call &&call) {
   char text[1024] = {0};
   gaze_message_t message = {text, sizeof text};
   const gaze_status_t status = call(&message);
   if (status != GAZE_OK) throw Error(status, std::string(what) + ": " + (text[0] ? text : "the host gave no message"));
}

/// @brief Runs `body` and turns whatever it throws into a status and a message.
template <class Body>
gaze_status_t guard(gaze_message_t *message, Body &&body) noexcept {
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
      write_message(message, e.what());
      return GAZE_ERROR_FAILED;
   } catch (...) {
      write_message(message, "unknown exception");
      return GAZE_ERROR_FAILED;
   }
}

/// @brief What every component shares: the host table, logging, the world queries.
class Component {
public:
   explicit Component(const gaze_host_t *host) noexcept : host_(host) {}
   virtual ~Component() = default;
   Component(const Component &) = delete;
   Component &operator=(const Component &) = delete;

   /// @brief Second-stage set-up, called once after creation; may use host services. Throw to fail.
   virtual void init() {}

   /// @brief Logs through the host (gaze.host.log/1) when it offers logging. [thread-safe]
   void log(gaze_log_severity_t severity, const std::string &text) const noexcept {
      const auto *service = host_ && host_->get_extension
                               ? static_cast<const gaze_host_log_t *>(host_->get_extension(host_, GAZE_HOST_LOG_ID))
                               : nullptr;
      if (service && service->log) service->log(host_, severity, text.c_str());
   }

   /// @brief The host's world queries (gaze.host.world/1), or nullptr when the host has none.
   const gaze_host_world_t *world_service() const noexcept {
      return host_ && host_->get_extension
                ? static_cast<const gaze_host_world_t *>(host_->get_extension(host_, GAZE_HOST_WORLD_ID))
                : nullptr;
   }

   const gaze_host_t *host() const noexcept { return host_; }

   /// @brief The C view of this instance handed to the host.
   gaze_component_t c_component{};

private:
   const gaze_host_t *host_;
};

/// @brief The object behind a C component pointer.
inline Component *object_of(const gaze_component_t *component) noexcept {
   return static_cast<Component *>(component->component_data);
}

/// @brief Base of utility components (interface gaze.utility/1).
class Utility : public Component {
public:
   using Component::Component;
   static constexpr gaze_component_kind_t kind = GAZE_KIND_UTILITY;
   static constexpr const char *interface_id = GAZE_UTILITY_ID;

   /// @brief Writes one finite score per view of `query` into `scores` (query.view_count entries).
   virtual void evaluate(const gaze_utility_query_t &query, double *scores) = 0;

   static const void *interface_table() noexcept {
      static const gaze_utility_t table = {&evaluate_trampoline};
      return &table;
   }

private:
   static gaze_status_t evaluate_trampoline(const gaze_component_t *component, const gaze_utility_query_t *query,
                                            double *scores, uint32_t capacity, uint32_t *count,
                                            gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!query || !count || (query->view_count > 0 && !scores))
            throw Error(GAZE_ERROR_INVALID_ARGUMENT, "evaluate: query, scores or score_count is NULL");
         if (capacity < query->view_count)
            throw Error(GAZE_ERROR_INVALID_ARGUMENT, "evaluate: scores has room for fewer values than views");
         static_cast<Utility *>(object_of(component))->evaluate(*query, scores);
         *count = query->view_count;
      });
   }
};

/// @brief Base of grasp synthesizers (interface gaze.grasp-synthesizer/1).
class GraspSynthesizer : public Component {
public:
   using Component::Component;
   static constexpr gaze_component_kind_t kind = GAZE_KIND_GRASP_SYNTHESIZER;
   static constexpr const char *interface_id = GAZE_GRASP_SYNTHESIZER_ID;

   /// @brief Plans grasps for `query` and pushes them best first to `sink`.
   virtual void plan(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) = 0;

   static const void *interface_table() noexcept {
      static const gaze_grasp_synthesizer_t table = {&plan_trampoline};
      return &table;
   }

private:
   static gaze_status_t plan_trampoline(const gaze_component_t *component, const gaze_grasp_query_t *query,
                                        const gaze_grasp_sink_t *sink, gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!query || !sink || !sink->push) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "plan: query or sink is NULL");
         static_cast<GraspSynthesizer *>(object_of(component))->plan(*query, *sink);
      });
   }
};

/// @brief Base of cameras (interface gaze.camera/1).
class Camera : public Component {
public:
   using Component::Component;
   static constexpr gaze_component_kind_t kind = GAZE_KIND_CAMERA;
   static constexpr const char *interface_id = GAZE_CAMERA_ID;

   virtual gaze_intrinsics_t intrinsics() const = 0;
   /// @brief Captures one frame at `pose` and pushes it to `sink`.
   virtual void capture(const gaze_pose_t &pose, uint64_t seed, const gaze_frame_sink_t &sink) = 0;

   static const void *interface_table() noexcept {
      static const gaze_camera_t table = {&intrinsics_trampoline, &capture_trampoline};
      return &table;
   }

private:
   static gaze_status_t intrinsics_trampoline(const gaze_component_t *component, gaze_intrinsics_t *out,
                                              gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!out) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "get_intrinsics: intrinsics is NULL");
         *out = static_cast<const Camera *>(object_of(component))->intrinsics();
      });
   }
   static gaze_status_t capture_trampoline(const gaze_component_t *component, const gaze_pose_t *pose, uint64_t seed,
                                           const gaze_frame_sink_t *sink, gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!pose || !sink) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: pose or sink is NULL");
         static_cast<Camera *>(object_of(component))->capture(*pose, seed, *sink);
      });
   }
};

/// @brief Base of robots (interface gaze.robot/1).
class Robot : public Component {
public:
   using Component::Component;
   static constexpr gaze_component_kind_t kind = GAZE_KIND_ROBOT;
   static constexpr const char *interface_id = GAZE_ROBOT_ID;

   virtual bool is_reachable(const gaze_pose_t &camera_pose) const = 0;
   virtual gaze_grasp_outcome_t execute_grasp(const gaze_grasp_t &grasp, uint64_t seed) = 0;

   static const void *interface_table() noexcept {
      static const gaze_robot_t table = {&reachable_trampoline, &execute_trampoline};
      return &table;
   }

private:
   static gaze_status_t reachable_trampoline(const gaze_component_t *component, const gaze_pose_t *pose,
                                             int32_t *reachable, gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!pose || !reachable) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "is_reachable: pose or result is NULL");
         *reachable = static_cast<const Robot *>(object_of(component))->is_reachable(*pose) ? 1 : 0;
      });
   }
   static gaze_status_t execute_trampoline(const gaze_component_t *component, const gaze_grasp_t *grasp, uint64_t seed,
                                           gaze_grasp_outcome_t *outcome, gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!grasp || !outcome) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "execute_grasp: grasp or outcome is NULL");
         *outcome = static_cast<Robot *>(object_of(component))->execute_grasp(*grasp, seed);
      });
   }
};

/// @brief The factory and entry for the component classes `Components...`. Each class derives from
/// one kind's base, has `static const gaze_component_descriptor_t descriptor` and a constructor
/// `(const gaze_host_t *, const Config &)`.
template <class... Components>
class Plugin {
public:
   static gaze_status_t init(const char *, gaze_message_t *) noexcept { return GAZE_OK; }
   static void deinit() noexcept {}
   static const void *get_factory(const char *factory_id) noexcept {
      return factory_id && std::strcmp(factory_id, GAZE_PLUGIN_FACTORY_ID) == 0 ? &factory_ : nullptr;
   }

private:
   static uint32_t count(const gaze_plugin_factory_t *) noexcept { return sizeof...(Components); }

   static const gaze_component_descriptor_t *descriptor(const gaze_plugin_factory_t *, uint32_t index) noexcept {
      static const gaze_component_descriptor_t *const all[] = {&Components::descriptor..., nullptr};
      return index < sizeof...(Components) ? all[index] : nullptr;
   }

   template <class C>
   static bool try_create(const gaze_host_t *host, const char *id, const Config &config,
                          const gaze_component_t **out) {
      if (std::strcmp(id, C::descriptor.id) != 0) return false;
      auto *object = new C(host, config);
      Component *base = object;
      base->c_component.abi_version = gaze_version_t GAZE_ABI_VERSION_INIT;
      base->c_component.descriptor = &C::descriptor;
      base->c_component.component_data = base;
      base->c_component.init = &init_trampoline;
      base->c_component.destroy = &destroy_trampoline;
      base->c_component.get_interface = &interface_trampoline<C>;
      *out = &base->c_component;
      return true;
   }

   static gaze_status_t create(const gaze_plugin_factory_t *, const gaze_host_t *host, const char *id,
                               const char *config_json, const gaze_component_t **out,
                               gaze_message_t *message) noexcept {
      return guard(message, [&] {
         if (!out || !id) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "create_component: id or component is NULL");
         *out = nullptr;
         Config config = Config::object();
         if (config_json && *config_json) {
            config = Config::parse(config_json, nullptr, false);
            if (config.is_discarded() || !config.is_object())
               throw Error(GAZE_ERROR_CONFIG, "config is not a JSON object");
         }
         if (!(try_create<Components>(host, id, config, out) || ...))
            throw Error(GAZE_ERROR_NOT_FOUND, std::string("this plugin has no component \"") + id + "\"");
      });
   }

   static gaze_status_t init_trampoline(const gaze_component_t *component, gaze_message_t *message) noexcept {
      return guard(message, [&] { object_of(component)->init(); });
   }
   static void destroy_trampoline(const gaze_component_t *component) noexcept { delete object_of(component); }

   template <class C>
   static const void *interface_trampoline(const gaze_component_t *, const char *id) noexcept {
      return id && std::strcmp(id, C::interface_id) == 0 ? C::interface_table() : nullptr;
   }

   static constexpr gaze_plugin_factory_t factory_ = {&count, &descriptor, &create};
};

} // namespace gaze::sdk

/// @brief Defines the plugin's one exported symbol for the listed component classes.
#define GAZE_SDK_PLUGIN(...)                                                                     \
   extern "C" GAZE_PLUGIN_EXPORT const gaze_plugin_entry_t gaze_plugin_entry = {                 \
      GAZE_ABI_VERSION_INIT, &::gaze::sdk::Plugin<__VA_ARGS__>::init,                            \
      &::gaze::sdk::Plugin<__VA_ARGS__>::deinit, &::gaze::sdk::Plugin<__VA_ARGS__>::get_factory};
