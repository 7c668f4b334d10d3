#include "plugins/grasp-oneshot/oneshot_options.h"

#include "core/common/error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace gaze::oneshot {

namespace {

const char *const kProfiles[] = {"fast", "paper", nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"models", GAZE_PARAM_JSON, "[]", 0, 0, nullptr,
    "grasp model files (gaze.grasp-model/1); empty: the shipped data/grasp-models/*.json"},
   {"hand", GAZE_PARAM_STRING, "\"\"", 0, 0, nullptr, "the gaze.hand/1 file; empty: the shipped DLR-HIT II-like hand"},
   {"profile", GAZE_PARAM_STRING, "\"fast\"", 0, 0, kProfiles, "the counts: fast (tests) or paper (Kopicki's scale)"},
   {"seeds", GAZE_PARAM_INTEGER, "0", 0, 1e7, nullptr, "initial grasps, shared among the models; 0: the profile's (fast 240, paper 10000)"},
   {"steps", GAZE_PARAM_INTEGER, "0", 0, 1e5, nullptr, "annealing steps per seed; 0: the profile's (fast 40, paper 500)"},
   {"selected", GAZE_PARAM_INTEGER, "0", 0, 1e6, nullptr, "annealed grasps scored with collisions, shared among the models; 0: the profile's (fast 130, paper 600)"},
   {"polish_count", GAZE_PARAM_INTEGER, "0", 0, 1e5, nullptr, "best grasps polished by NLopt, shared among the models; 0: the profile's (fast 5, paper 50)"},
   {"polish_evaluations", GAZE_PARAM_INTEGER, "0", 0, 1e6, nullptr, "objective calls per polish; 0: the profile's (fast 40, paper 100)"},
   {"threads", GAZE_PARAM_INTEGER, "0", 0, 256, nullptr,
    "threads the search runs on (the grasps do not depend on it); 0: the profile's (fast 1, paper all hardware threads)"},
   {"query_samples", GAZE_PARAM_INTEGER, "0", 0, 1e7, nullptr, "pose samples per link density; 0: the profile's (fast 600, paper 1000)"},
   {"max_grasps", GAZE_PARAM_INTEGER, "100", 1, 1e6, nullptr, "grasps pushed at most when the query says 0"},
   {"collision_weight", GAZE_PARAM_NUMBER, "20000", 0, 1e9, nullptr, "score per metre of total penetration depth into Γ"},
   {"collision_point_radius", GAZE_PARAM_NUMBER, "0.002", 1e-5, 0.05, nullptr, "Γ's points as spheres of this radius, metres"},
   {"quality_weight", GAZE_PARAM_NUMBER, "0", 0, 1e3, nullptr,
    "w of ε as one more expert: rank by score per link + w ln(ε + 0.001), ε 0 where not computed; 0: Kopicki's ranking"},
   {"keep_above_support", GAZE_PARAM_BOOLEAN, "true", 0, 0, nullptr,
    "the hand's primitives below Γ's lowest point (the support the object rests on, world z up) count as penetration"},
   {"log_floor", GAZE_PARAM_NUMBER, "-20", -1000, 0, nullptr, "a link away from every pose sample adds this log density"},
   {"feature_bandwidth", GAZE_PARAM_NUMBER, "10", 1e-3, 1e4, nullptr, "σ of the curvature match, 1/m"},
   {"position_bandwidth", GAZE_PARAM_NUMBER, "0.005", 1e-5, 1, nullptr, "σ of the pose kernels' position, metres"},
   {"rotation_bandwidth", GAZE_PARAM_NUMBER, "0.35", 1e-3, 3.2, nullptr, "σ of the pose kernels' rotation, radians"},
   {"isotropic_curvature", GAZE_PARAM_NUMBER, "5", 0, 1e4, nullptr, "below this k1 − k2 (1/m) a sample turns about the normal by any angle"},
   {"configuration_bandwidth", GAZE_PARAM_NUMBER, "0.15", 1e-4, 10, nullptr, "σ of the configuration kernels, radians"},
   {"gamma_min", GAZE_PARAM_NUMBER, "0.6", 0, 3, nullptr, "least closure along the approach path searched"},
   {"gamma_max", GAZE_PARAM_NUMBER, "1.15", 0, 3, nullptr, "largest closure searched (> 1 closes past the demonstration)"},
   {"step_position", GAZE_PARAM_NUMBER, "0.008", 0, 1, nullptr, "annealing step of the wrist, metres"},
   {"step_rotation", GAZE_PARAM_NUMBER, "0.12", 0, 3.2, nullptr, "annealing step of the wrist, radians"},
   {"step_gamma", GAZE_PARAM_NUMBER, "0.06", 0, 3, nullptr, "annealing step of the closure"},
   {"initial_temperature", GAZE_PARAM_NUMBER, "2", 1e-6, 1e6, nullptr, "annealing temperature at the first step"},
   {"final_temperature", GAZE_PARAM_NUMBER, "0.05", 1e-6, 1e6, nullptr, "annealing temperature at the last step"},
   {"cluster_position", GAZE_PARAM_NUMBER, "0.01", 0, 1, nullptr, "grasps with wrists this near (metres) …"},
   {"cluster_rotation", GAZE_PARAM_NUMBER, "0.25", 0, 3.2, nullptr, "… and turned less than this (radians) are duplicates"},
   {"waypoints", GAZE_PARAM_INTEGER, "12", 10, 1000, nullptr, "waypoints of the reach trajectory τ"},
   {"squeeze_gamma", GAZE_PARAM_NUMBER, "0.25", 0, 3, nullptr, "the squeeze target closes this much further along the path"},
   {"contact_distance", GAZE_PARAM_NUMBER, "0.01", 1e-4, 0.1, nullptr, "Γ points this near an involved link are its contacts, metres"},
   {"contact_lambda", GAZE_PARAM_NUMBER, "20000", 0, 1e9, nullptr, "contact weight ∝ exp(−λ d²), 1/m²"},
   {"contacts_per_link", GAZE_PARAM_INTEGER, "6", 1, 1000, nullptr, "contacts kept per involved link (the nearest)"},
   {"compute_quality", GAZE_PARAM_BOOLEAN, "true", 0, 0, nullptr, "Ferrari–Canny ε of each grasp's contacts (else NaN)"},
   {"quality_count", GAZE_PARAM_INTEGER, "10", 0, 1e6, nullptr, "ε for the best this many grasps (NaN for the rest)"},
   {"friction", GAZE_PARAM_NUMBER, "0.5", 0, 10, nullptr, "μ for ε"},
   {"lift_check", GAZE_PARAM_INTEGER, "0", 0, 1000, nullptr,
    "the best this many grasps are tried, until one lifts, by the MuJoCo lift test on a stand-in built from Γ; 0: no check"},
   {"lift_check_mass", GAZE_PARAM_NUMBER, "0.3", 0.001, 100, nullptr, "kg the stand-in weighs"},
   {"lift_check_cell", GAZE_PARAM_NUMBER, "0.005", 0.001, 0.1, nullptr, "edge of Γ's cells that become the stand-in's boxes, metres"},
   {"lift_check_smoothing", GAZE_PARAM_NUMBER, "0.006", 0, 0.05, nullptr,
    "radius over which Γ's points are settled onto their surface before they become the stand-in, metres; 0: as seen"},
   {"lift_check_inset", GAZE_PARAM_NUMBER, "0.0025", 0, 0.05, nullptr,
    "metres Γ's points then move into the object (half a cell puts the cells' outer faces on the surface, on average)"},
   {"lift_check_hand_friction", GAZE_PARAM_NUMBER, "0.8", 0.01, 10, nullptr,
    "sliding friction of the hand in the stand-in's test (gaze.robot.sim's is 0.8)"},
   {"lift_check_shift", GAZE_PARAM_NUMBER, "0", 0, 0.05, nullptr,
    "metres; > 0: a grasp passes only if it also lifts the stand-in moved this far along ±x and ±y"},
   {"lift_check_turn", GAZE_PARAM_NUMBER, "0", 0, 0.5, nullptr,
    "radians; > 0: a grasp passes only if it also lifts the stand-in turned this far each way about the vertical"},
   {"lift_check_weight", GAZE_PARAM_NUMBER, "100", 0, 1e6, nullptr,
    "added to the score of the first grasp that lifted the stand-in; 0: all are tried and only reported"},
   {"time_limit", GAZE_PARAM_NUMBER, "30", 0.001, 1e5, nullptr, "seconds of wall time when the query gives none"},
};

double number(const nlohmann::json &config, const char *key, double fallback) {
   if (!config.contains(key)) return fallback;
   if (!config[key].is_number()) fail(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not a number");
   return config[key].get<double>();
}

bool flag(const nlohmann::json &config, const char *key, bool fallback) {
   if (!config.contains(key)) return fallback;
   if (!config[key].is_boolean()) fail(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not a boolean");
   return config[key].get<bool>();
}

uint32_t count(const nlohmann::json &config, const char *key, uint32_t profile) {
   const double v = number(config, key, 0.0);
   if (v < 0 || v != std::floor(v) || v > 4e9) fail(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not a count");
   return v == 0 ? profile : static_cast<uint32_t>(v);
}

} // namespace

PlannerOptions profile_options(const std::string &profile) {
   PlannerOptions o;
   if (profile == "fast") {
      o.generation.seeds = 240;
      o.generation.steps = 40;
      o.generation.selected = 130;
      o.generation.polish_count = 5;
      o.generation.polish_evaluations = 40;
      o.generation.threads = 1;
      o.density.samples = 600;
   } else if (profile == "paper") {
      o.generation.seeds = 10000;
      o.generation.steps = 500;
      o.generation.selected = 600;
      o.generation.polish_count = 50;
      o.generation.polish_evaluations = 100;
      o.generation.threads = 0;
      o.density.samples = 1000;
   } else {
      fail(GAZE_ERROR_CONFIG, "config key \"profile\": \"" + profile + "\" is neither fast nor paper");
   }
   return o;
}

const gaze_param_descriptor_t *oneshot_params(size_t *n) noexcept {
   *n = sizeof kParams / sizeof kParams[0];
   return kParams;
}

PlannerOptions planner_options(const nlohmann::json &config) {
   const std::string profile = config.contains("profile") && config["profile"].is_string() ? config["profile"].get<std::string>() : "fast";
   PlannerOptions o = profile_options(profile);
   GenerationOptions &g = o.generation;
   g.seeds = count(config, "seeds", g.seeds);
   g.steps = count(config, "steps", g.steps);
   g.selected = count(config, "selected", g.selected);
   g.polish_count = count(config, "polish_count", g.polish_count);
   g.polish_evaluations = count(config, "polish_evaluations", g.polish_evaluations);
   g.threads = count(config, "threads", g.threads);
   if (g.threads > 256) fail(GAZE_ERROR_CONFIG, "config key \"threads\": above 256");
   o.density.samples = count(config, "query_samples", o.density.samples);
   o.max_grasps = count(config, "max_grasps", o.max_grasps);
   o.objective.collision_weight = number(config, "collision_weight", o.objective.collision_weight);
   o.collision_point_radius = number(config, "collision_point_radius", o.collision_point_radius);
   o.objective.log_floor = number(config, "log_floor", o.objective.log_floor);
   o.density.feature_bandwidth = number(config, "feature_bandwidth", o.density.feature_bandwidth);
   o.density.position_bandwidth = number(config, "position_bandwidth", o.density.position_bandwidth);
   o.density.rotation_bandwidth = number(config, "rotation_bandwidth", o.density.rotation_bandwidth);
   o.density.isotropic_curvature = number(config, "isotropic_curvature", o.density.isotropic_curvature);
   o.configuration_bandwidth = number(config, "configuration_bandwidth", o.configuration_bandwidth);
   g.gamma_min = number(config, "gamma_min", g.gamma_min);
   g.gamma_max = number(config, "gamma_max", g.gamma_max);
   g.step_position = number(config, "step_position", g.step_position);
   g.step_rotation = number(config, "step_rotation", g.step_rotation);
   g.step_gamma = number(config, "step_gamma", g.step_gamma);
   g.initial_temperature = number(config, "initial_temperature", g.initial_temperature);
   g.final_temperature = number(config, "final_temperature", g.final_temperature);
   g.cluster_position = number(config, "cluster_position", g.cluster_position);
   g.cluster_rotation = number(config, "cluster_rotation", g.cluster_rotation);
   o.objective.waypoints = static_cast<int>(count(config, "waypoints", static_cast<uint32_t>(o.objective.waypoints)));
   o.output.squeeze_gamma = number(config, "squeeze_gamma", o.output.squeeze_gamma);
   o.output.contact_distance = number(config, "contact_distance", o.output.contact_distance);
   o.output.contact_lambda = number(config, "contact_lambda", o.output.contact_lambda);
   o.output.contacts_per_link = count(config, "contacts_per_link", o.output.contacts_per_link);
   o.output.compute_quality = flag(config, "compute_quality", o.output.compute_quality);
   o.quality_weight = number(config, "quality_weight", o.quality_weight);
   if (o.quality_weight < 0) fail(GAZE_ERROR_CONFIG, "config key \"quality_weight\": below 0");
   o.keep_above_support = flag(config, "keep_above_support", o.keep_above_support);
   o.output.quality_count = static_cast<uint32_t>(number(config, "quality_count", o.output.quality_count));
   o.output.friction = number(config, "friction", o.output.friction);
   o.lift_check.count = count(config, "lift_check", 0);
   o.lift_check.mass = number(config, "lift_check_mass", o.lift_check.mass);
   o.lift_check.cell = number(config, "lift_check_cell", o.lift_check.cell);
   o.lift_check.smoothing = number(config, "lift_check_smoothing", o.lift_check.smoothing);
   o.lift_check.inset = number(config, "lift_check_inset", o.lift_check.inset);
   o.lift_check.hand_friction = number(config, "lift_check_hand_friction", o.lift_check.hand_friction);
   o.lift_check.shift = number(config, "lift_check_shift", o.lift_check.shift);
   o.lift_check.turn = number(config, "lift_check_turn", o.lift_check.turn);
   o.lift_check.weight = number(config, "lift_check_weight", o.lift_check.weight);
   o.lift_check.threads = g.threads;
   if (g.gamma_min > g.gamma_max) fail(GAZE_ERROR_CONFIG, "config key \"gamma_min\": above gamma_max");
   if (g.final_temperature > g.initial_temperature)
      fail(GAZE_ERROR_CONFIG, "config key \"final_temperature\": above initial_temperature");
   return o;
}

} // namespace gaze::oneshot
