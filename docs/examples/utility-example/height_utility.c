/* org.example.utility.height: a third-party view utility written in plain C11 against the gaze plugin
 * ABI alone (no SDK, no C++, no JSON library). It scores each candidate view by the height of its
 * camera above the table (the world z axis points up from the table, types.h), so that
 * "prefer": "high" favours looking down from above and "prefer": "low" favours side views.
 *
 * Deterministic (the score is a pure function of the pose and the config) and reentrant (evaluate
 * reads only state that is fixed after creation), so it lists both features.
 *
 * Build: see CMakeLists.txt beside this file (find_package(gaze) and the target gaze::abi), or
 *   cc -std=c11 -fPIC -shared -fvisibility=hidden $(pkg-config --cflags gaze) height_utility.c \
 *      -o libexample_utility_height.so */
#include <gaze/gaze_plugin.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- messages ------------------------------------------------------------------------------------ */

/* Copies `text` into the caller's buffer, truncated to its capacity; a NULL buffer wants no text. */
static void write_message(gaze_message_t *message, const char *text) {
   size_t n;
   if (!message || !message->text || message->capacity == 0) return;
   n = strlen(text);
   if (n > message->capacity - 1) n = message->capacity - 1;
   memcpy(message->text, text, n);
   message->text[n] = '\0';
}

static gaze_status_t fail(gaze_message_t *message, gaze_status_t status, const char *text) {
   write_message(message, text);
   return status;
}

/* ---- the descriptor ------------------------------------------------------------------------------ */

static const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, GAZE_FEATURE_REENTRANT, NULL};
static const char *const kPreferChoices[] = {"high", "low", NULL};

/* The host checks every config against this table before the factory sees it: "prefer" must be one
 * of the choices, any other key is refused, and a missing key gets default_json. */
static const gaze_param_descriptor_t kParams[] = {
   {"prefer", GAZE_PARAM_STRING, "\"high\"", 0.0, 0.0, kPreferChoices,
    "\"high\": the higher the camera above the table, the better; \"low\": the lower, the better"},
};

static const gaze_component_descriptor_t kDescriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_UTILITY,
   "org.example.utility.height",
   "Camera height utility (example)",
   "Example Org",
   "1.0.0",
   "Scores each view by the height of its camera above the table; an example of a plain C plugin.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

/* ---- a minimal reader for the config ------------------------------------------------------------- */
/* The config is a JSON object. The host has already validated it against kParams and filled in the
 * defaults, but a factory must not trust that blindly (another host, or gaze-validate, may call it
 * directly), so this reader parses the top level properly and refuses what it does not understand. */

typedef struct reader {
   const char *p;
} reader_t;

static void skip_space(reader_t *r) {
   while (*r->p == ' ' || *r->p == '\t' || *r->p == '\n' || *r->p == '\r') ++r->p;
}

/* Reads a JSON string into `out` (at most `capacity` bytes with the NUL; longer strings are
 * refused). Escapes other than \" \\ \/ are refused too: no valid value of "prefer" needs them. */
static int read_string(reader_t *r, char *out, size_t capacity) {
   size_t n = 0;
   if (*r->p != '"') return 0;
   ++r->p;
   while (*r->p != '"') {
      char c = *r->p;
      if (c == '\0' || (unsigned char)c < 0x20) return 0;
      if (c == '\\') {
         ++r->p;
         if (*r->p != '"' && *r->p != '\\' && *r->p != '/') return 0;
         c = *r->p;
      }
      if (n + 1 >= capacity) return 0;
      out[n++] = c;
      ++r->p;
   }
   ++r->p;
   out[n] = '\0';
   return 1;
}

/* Parses `json` (NULL or "" mean "{}") and sets *prefer_low. Returns GAZE_OK or GAZE_ERROR_CONFIG
 * with the reason, naming the key. */
static gaze_status_t parse_config(const char *json, int *prefer_low, gaze_message_t *message) {
   reader_t r;
   char key[32];
   char value[32];
   *prefer_low = 0;
   if (!json || !*json) return GAZE_OK;
   r.p = json;
   skip_space(&r);
   if (*r.p != '{') return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config is not a JSON object");
   ++r.p;
   skip_space(&r);
   if (*r.p == '}') {
      ++r.p;
   } else {
      for (;;) {
         skip_space(&r);
         if (!read_string(&r, key, sizeof key))
            return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config has a malformed or unknown key (known keys: prefer)");
         if (strcmp(key, "prefer") != 0)
            return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: unknown config key (known keys: prefer)");
         skip_space(&r);
         if (*r.p != ':') return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config is not valid JSON");
         ++r.p;
         skip_space(&r);
         if (!read_string(&r, value, sizeof value))
            return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config key \"prefer\": expected \"high\" or \"low\"");
         if (strcmp(value, "high") == 0) *prefer_low = 0;
         else if (strcmp(value, "low") == 0) *prefer_low = 1;
         else return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config key \"prefer\": expected \"high\" or \"low\"");
         skip_space(&r);
         if (*r.p == ',') {
            ++r.p;
            continue;
         }
         if (*r.p == '}') {
            ++r.p;
            break;
         }
         return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config is not valid JSON");
      }
   }
   skip_space(&r);
   if (*r.p != '\0') return fail(message, GAZE_ERROR_CONFIG, "org.example.utility.height: config has text after the JSON object");
   return GAZE_OK;
}

/* ---- the component ------------------------------------------------------------------------------- */

/* One instance. `base` is the table the host sees; its component_data points back here. Nothing
 * changes after create, which is what makes evaluate reentrant. */
typedef struct height_utility {
   gaze_component_t base;
   const gaze_host_t *host; /* valid until destroy */
   int prefer_low;
} height_utility_t;

static const height_utility_t *self_of(const gaze_component_t *component) {
   return (const height_utility_t *)component->component_data;
}

/* [instance-thread]; [thread-safe] as the descriptor lists "reentrant". */
static gaze_status_t evaluate(const gaze_component_t *component, const gaze_utility_query_t *query, double *scores,
                              uint32_t score_capacity, uint32_t *score_count, gaze_message_t *message) {
   const height_utility_t *self;
   uint32_t i;
   if (!component || !query || !score_count)
      return fail(message, GAZE_ERROR_INVALID_ARGUMENT, "evaluate: component, query or score_count is NULL");
   if (query->view_count > 0 && (!query->views || !scores))
      return fail(message, GAZE_ERROR_INVALID_ARGUMENT, "evaluate: views or scores is NULL with view_count > 0");
   if (score_capacity < query->view_count)
      return fail(message, GAZE_ERROR_INVALID_ARGUMENT, "evaluate: scores has room for fewer values than views");
   self = self_of(component);
   for (i = 0; i < query->view_count; ++i) {
      const double height = query->views[i].pose.position.z; /* metres above the table plane z = 0 */
      if (!isfinite(height)) return fail(message, GAZE_ERROR_INVALID_ARGUMENT, "evaluate: a view's position is not finite");
      scores[i] = self->prefer_low ? -height : height;
   }
   *score_count = query->view_count;
   return GAZE_OK;
}

static const gaze_utility_t kUtility = {evaluate};

/* [main-thread] */
static gaze_status_t component_init(const gaze_component_t *component, gaze_message_t *message) {
   const height_utility_t *self = self_of(component);
   const gaze_host_log_t *log = NULL;
   (void)message;
   /* Host services are optional: ask, and do without when the host lacks one. */
   if (self->host && self->host->get_extension)
      log = (const gaze_host_log_t *)self->host->get_extension(self->host, GAZE_HOST_LOG_ID);
   if (log && log->log)
      log->log(self->host, GAZE_LOG_DEBUG, self->prefer_low ? "created, prefer = low" : "created, prefer = high");
   return GAZE_OK;
}

/* [main-thread] */
static void component_destroy(const gaze_component_t *component) {
   free((void *)self_of(component));
}

/* [thread-safe] */
static const void *component_get_interface(const gaze_component_t *component, const char *interface_id) {
   (void)component;
   return interface_id && strcmp(interface_id, GAZE_UTILITY_ID) == 0 ? (const void *)&kUtility : NULL;
}

/* ---- the factory --------------------------------------------------------------------------------- */

static uint32_t get_component_count(const gaze_plugin_factory_t *factory) {
   (void)factory;
   return 1;
}

static const gaze_component_descriptor_t *get_component_descriptor(const gaze_plugin_factory_t *factory,
                                                                   uint32_t index) {
   (void)factory;
   return index == 0 ? &kDescriptor : NULL;
}

static gaze_status_t create_component(const gaze_plugin_factory_t *factory, const gaze_host_t *host,
                                      const char *component_id, const char *config_json,
                                      const gaze_component_t **component, gaze_message_t *message) {
   height_utility_t *self;
   int prefer_low = 0;
   gaze_status_t status;
   (void)factory;
   if (!component) return fail(message, GAZE_ERROR_INVALID_ARGUMENT, "create_component: component is NULL");
   *component = NULL;
   if (!component_id || strcmp(component_id, kDescriptor.id) != 0)
      return fail(message, GAZE_ERROR_NOT_FOUND, "this plugin has only the component org.example.utility.height");
   status = parse_config(config_json, &prefer_low, message);
   if (status != GAZE_OK) return status;
   self = (height_utility_t *)calloc(1, sizeof *self);
   if (!self) return fail(message, GAZE_ERROR_OUT_OF_MEMORY, "out of memory");
   self->base.abi_version = (gaze_version_t)GAZE_ABI_VERSION_INIT;
   self->base.descriptor = &kDescriptor;
   self->base.component_data = self;
   self->base.init = component_init;
   self->base.destroy = component_destroy;
   self->base.get_interface = component_get_interface;
   self->host = host;
   self->prefer_low = prefer_low;
   *component = &self->base;
   return GAZE_OK;
}

static const gaze_plugin_factory_t kFactory = {get_component_count, get_component_descriptor, create_component};

/* ---- the entry: the one exported symbol --------------------------------------------------------- */

static gaze_status_t plugin_init(const char *plugin_path, gaze_message_t *message) {
   (void)plugin_path;
   (void)message;
   return GAZE_OK;
}

static void plugin_deinit(void) {}

static const void *plugin_get_factory(const char *factory_id) {
   return factory_id && strcmp(factory_id, GAZE_PLUGIN_FACTORY_ID) == 0 ? (const void *)&kFactory : NULL;
}

const gaze_plugin_entry_t gaze_plugin_entry = {GAZE_ABI_VERSION_INIT, plugin_init, plugin_deinit, plugin_get_factory};
