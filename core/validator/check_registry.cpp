// The table of checks: names, one-sentence descriptions and bodies, in the order they run.
#include "core/validator/check.h"
#include "core/validator/checks.h"

namespace gaze::validator {

const std::vector<Check> &all_checks() {
   static const std::vector<Check> checks = {
      {"loads", "The file loads through the real host loader (dlopen RTLD_NOW | RTLD_LOCAL), exports gaze_plugin_entry "
                "with a compatible ABI and initialises; on failure the host's own refusal is shown.",
       &check_loads},
      {"entry-functions", "The entry's init, deinit and get_factory are set, and get_factory gives the plugin factory "
                          "but NULL for an unknown factory id.",
       &check_entry_functions},
      {"factory-consistency", "The factory's functions are set, its count matches its descriptors, the index equal to "
                              "the count gives NULL and component ids are unique.",
       &check_factory_consistency},
      {"descriptor-fields", "Every descriptor passes the host's descriptor checks (ABI stamp, kind, reverse-DNS id, "
                            "strings, NULL-terminated features, sane params).",
       &check_descriptor_fields},
      {"unknown-id-refused", "create_component with an id the factory does not list returns GAZE_ERROR_NOT_FOUND with "
                             "a message and leaves the out pointer NULL.",
       &check_unknown_id_refused},
      {"create-destroy", "Each component is created with its defaults, initialised, asked for its kind's interface "
                         "and destroyed, 25 times, with a strict host that sees misuse.",
       &check_create_destroy},
      {"config-errors", "Malformed JSON, a JSON array, an unknown key and a wrong type are refused with "
                        "GAZE_ERROR_CONFIG naming the key, and the plugin itself refuses malformed JSON.",
       &check_config_errors},
      {"interface-tables", "Each component's interface for its kind is there with every function set, and an unknown "
                           "interface id gives NULL.",
       &check_interface_tables},
      {"utility-finite-scores", "On seeded random view sets (0, 1, 34, 200 views) and unkind ones, a utility gives one "
                                "finite score per view, through the host's checked evaluate.",
       &check_utility_finite_scores},
      {"utility-deterministic", "A utility listing \"deterministic\" gives bit-identical scores for the same query "
                                "and seed, across calls and across fresh instances.",
       &check_utility_deterministic},
      {"reentrant-threads", "A utility listing \"reentrant\" evaluated from 4 threads at once on one instance gives "
                            "the scores it gives serially.",
       &check_reentrant_threads},
      {"no-exceptions", "Calls with hostile but legal inputs (no message buffer, \"{}\" config, unknown ids, odd "
                        "view sets) never let a C++ exception out of the plugin.",
       &check_no_exceptions},
      {"grasp-synthesizer-plan", "A grasp synthesizer's plan on the validation can pushes well-formed grasps, best first, "
                                 "fitting the hand, the same for the same seed when deterministic.",
       &check_grasp_synthesizer_plan},
      {"camera-capture", "A camera's capture pushes one well-formed frame per call (intrinsics and pose as asked), "
                         "the same for the same pose and seed.",
       &check_camera_capture},
      {"robot-execute", "A robot's is_reachable is stable, execute_grasp of a grasp closing on air gives a "
                        "well-formed outcome (the same for the same seed when deterministic), a wrong joint count is refused.",
       &check_robot_execute},
   };
   return checks;
}

} // namespace gaze::validator
