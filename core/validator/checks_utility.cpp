// Checks of what a utility answers: finite scores, one per view; the same scores for the same
// query and seed when it says "deterministic"; the same scores under concurrency when "reentrant".
// Every call goes through the host's evaluate_utility, so the host's own checks apply.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/plugin/plugin_host.h"
#include "core/plugin/utility_call.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/view_sets.h"

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace gaze::validator {

namespace {

/// The utilities of the plugin, or a skip naming what it offers instead.
std::vector<const ComponentRecord *> utilities_of(const HostedPlugin &plugin, const char *feature = nullptr) {
   std::vector<const ComponentRecord *> utilities = plugin.of_kind(GAZE_KIND_UTILITY);
   if (utilities.empty()) skip_check("the plugin offers no utility component");
   if (!feature) return utilities;
   std::vector<const ComponentRecord *> with;
   for (const ComponentRecord *record : utilities)
      if (has_feature(*record->descriptor, feature)) with.push_back(record);
   if (with.empty()) skip_check(std::string("no utility lists \"") + feature + "\"");
   return with;
}

/// The host's instance of `id`. When the host cannot create it, checks that need an instance have
/// nothing to look at: `create-destroy` reports why.
std::unique_ptr<ComponentInstance> create_utility(HostedPlugin &plugin, const std::string &id) {
   try {
      return plugin.host().create(id, nullptr);
   } catch (const Error &e) {
      skip_check("the host cannot create " + id + ", see `create-destroy`: " + e.what());
   }
}

/// How a failing evaluate ends a check: `failed` where scoring is the rule checked, else `skipped`
/// pointing to the check that is.
enum class OnError { fail, skip };

/// Scores `set` through the host, with the validation world. A utility that needs what the validator
/// cannot offer (a grasp, a hand) answers NOT_AVAILABLE: that ends the check as skipped, not failed.
std::vector<double> scores_of(const ComponentInstance &utility, const ViewSet &set, OnError on_error) {
   const gaze_utility_query_t query = make_query(set);
   std::vector<double> scores(query.view_count);
   try {
      evaluate_utility(utility, query, scores.data(), query.view_count);
   } catch (const Error &e) {
      if (e.status() == GAZE_ERROR_NOT_AVAILABLE)
         skip_check(utility.id() + " needs a host service this validator lacks (" + e.what() + ")");
      const std::string what = std::string(e.what()) + " [" + status_name(e.status()) + "], on " + set.label;
      if (on_error == OnError::skip) skip_check("its scores fail the host's checks, see `utility-finite-scores`: " + what);
      fail_check(what);
   }
   return scores;
}

std::string exact(double v) {
   char text[64];
   std::snprintf(text, sizeof text, "%.17g (%a)", v, v);
   return text;
}

/// Empty when `a` and `b` are the same bits, else which view differs and how.
std::string difference(const std::vector<double> &a, const std::vector<double> &b) {
   if (a.size() != b.size()) return std::to_string(a.size()) + " scores, then " + std::to_string(b.size());
   for (size_t i = 0; i < a.size(); ++i)
      if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0)
         return "view " + std::to_string(i) + " scored " + exact(a[i]) + ", then " + exact(b[i]);
   return {};
}

/// The non-empty standard sets: where a difference can show.
std::vector<ViewSet> scored_sets() {
   std::vector<ViewSet> sets;
   for (ViewSet &set : standard_view_sets())
      if (!set.views.empty()) sets.push_back(std::move(set));
   return sets;
}

} // namespace

std::string check_utility_finite_scores(const std::string &path) {
   HostedPlugin plugin(path);
   const auto utilities = utilities_of(plugin);
   std::vector<ViewSet> sets = standard_view_sets();
   for (ViewSet &set : hostile_view_sets()) sets.push_back(std::move(set));
   for (const ComponentRecord *record : utilities) {
      auto utility = create_utility(plugin, record->descriptor->id);
      for (const ViewSet &set : sets) scores_of(*utility, set, OnError::fail);
   }
   return count_of(utilities.size(), "utility", "utilities") + " x " + std::to_string(sets.size()) +
          " view sets (0, 1, 34, 200 random views looking at the object; NULL views, a camera at the centre, far, "
          "identical, all visited, 1x1 camera, 2000 views): one finite score per view";
}

std::string check_utility_deterministic(const std::string &path) {
   HostedPlugin plugin(path);
   const auto utilities = utilities_of(plugin, GAZE_FEATURE_DETERMINISTIC);
   const std::vector<ViewSet> sets = scored_sets();
   for (const ComponentRecord *record : utilities) {
      const std::string id = record->descriptor->id;
      auto compare = [&](const std::vector<std::vector<double>> &expected, const ComponentInstance &utility,
                         const char *when, bool reverse) {
         for (size_t k = 0; k < sets.size(); ++k) {
            const size_t i = reverse ? sets.size() - 1 - k : k;
            const std::string diff = difference(expected[i], scores_of(utility, sets[i], OnError::skip));
            if (!diff.empty())
               fail_check(id + " lists \"deterministic\" but its scores change " + when + ": on " + sets[i].label +
                          ", " + diff);
         }
      };
      auto first = create_utility(plugin, id);
      std::vector<std::vector<double>> expected;
      for (const ViewSet &set : sets) expected.push_back(scores_of(*first, set, OnError::skip));
      compare(expected, *first, "between calls on one instance", false);
      // Other queries in between, in another order: state carried from call to call shows here.
      compare(expected, *first, "when the queries come in another order", true);
      auto second = create_utility(plugin, id);
      compare(expected, *second, "between two live instances", false);
      first.reset();
      second.reset();
      auto fresh = create_utility(plugin, id);
      compare(expected, *fresh, "between instances created one after the other", false);
   }
   return count_of(utilities.size(), "deterministic utility", "deterministic utilities") + ": bit-identical scores on " +
          std::to_string(sets.size()) + " view sets across repeated calls, reordered calls and fresh instances";
}

std::string check_reentrant_threads(const std::string &path) {
   HostedPlugin plugin(path);
   const auto utilities = utilities_of(plugin, GAZE_FEATURE_REENTRANT);
   // Overlap is what is checked, not volume: sets of up to 34 views, so a utility that really works
   // (ray casting a populated validation world) finishes well within the check's time limit.
   std::vector<ViewSet> sets;
   for (ViewSet &set : scored_sets())
      if (set.views.size() <= 34) sets.push_back(std::move(set));
   constexpr int kThreads = 4;
   constexpr int kRounds = 3;
   bool all_deterministic = true;
   for (const ComponentRecord *record : utilities) {
      const bool deterministic = has_feature(*record->descriptor, GAZE_FEATURE_DETERMINISTIC);
      all_deterministic = all_deterministic && deterministic;
      auto utility = create_utility(plugin, record->descriptor->id);
      std::vector<std::vector<double>> serial;
      for (const ViewSet &set : sets) serial.push_back(scores_of(*utility, set, OnError::skip));

      std::mutex mutex;
      std::condition_variable start_signal;
      bool started = false;
      std::string first_problem;
      auto worker = [&](int thread) {
         {
            // All threads enter the plugin together, so the calls really overlap.
            std::unique_lock<std::mutex> lock(mutex);
            start_signal.wait(lock, [&] { return started; });
         }
         for (int round = 0; round < kRounds; ++round)
            for (size_t k = 0; k < sets.size(); ++k) {
               const size_t i = (k + static_cast<size_t>(thread) * 3 + static_cast<size_t>(round)) % sets.size();
               const gaze_utility_query_t query = make_query(sets[i]);
               std::vector<double> scores(query.view_count);
               std::string problem;
               try {
                  evaluate_utility(*utility, query, scores.data(), query.view_count);
                  if (deterministic) {
                     const std::string diff = difference(serial[i], scores);
                     if (!diff.empty())
                        problem = "on " + sets[i].label + " thread " + std::to_string(thread) +
                                  " got other scores than a serial call: " + diff;
                  }
               } catch (const std::exception &e) {
                  problem = std::string(e.what()) + ", on " + sets[i].label + " in thread " + std::to_string(thread);
               }
               if (!problem.empty()) {
                  std::lock_guard<std::mutex> lock(mutex);
                  if (first_problem.empty()) first_problem = problem;
                  return;
               }
            }
      };
      std::vector<std::thread> threads;
      for (int t = 0; t < kThreads; ++t) threads.emplace_back(worker, t);
      {
         std::lock_guard<std::mutex> lock(mutex);
         started = true;
      }
      start_signal.notify_all();
      for (std::thread &t : threads) t.join();
      if (!first_problem.empty())
         fail_check(utility->id() + " lists \"reentrant\" but concurrent evaluate calls on one instance fail: " +
                    first_problem);
   }
   return count_of(utilities.size(), "reentrant utility", "reentrant utilities") + ": " + std::to_string(kThreads) + " threads x " +
          std::to_string(kRounds) + " rounds x " + std::to_string(sets.size()) + " view sets on one instance" +
          (all_deterministic ? ", equal to the serial scores" : ", finite and counted (not deterministic, so not compared)");
}

} // namespace gaze::validator
