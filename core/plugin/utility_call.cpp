#include "core/plugin/utility_call.h"

#include "core/common/error.h"
#include "core/common/grasp_check.h"
#include "core/common/message.h"
#include "core/common/pose_check.h"
#include "core/plugin/plugin_call.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace gaze {

void check_utility_query(const gaze_utility_query_t &q) {
   if (q.view_count > 0 && !q.views) fail(GAZE_ERROR_INVALID_ARGUMENT, "views is NULL with view_count " + std::to_string(q.view_count));
   for (uint32_t i = 0; i < q.view_count; ++i) {
      if (q.views[i].index != i)
         fail(GAZE_ERROR_INVALID_ARGUMENT, "views[" + std::to_string(i) + "].index is " + std::to_string(q.views[i].index) +
                                               "; a view's index must equal its position in the set");
      check_pose(q.views[i].pose, "views[" + std::to_string(i) + "].pose");
   }
   if (q.visited_count > 0 && !q.visited)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "visited is NULL with visited_count " + std::to_string(q.visited_count));
   std::vector<bool> seen(q.view_count, false);
   for (uint32_t i = 0; i < q.visited_count; ++i) {
      const uint32_t v = q.visited[i];
      if (v >= q.view_count)
         fail(GAZE_ERROR_INVALID_ARGUMENT, "visited[" + std::to_string(i) + "] = " + std::to_string(v) +
                                               " is not a view of the set (it has " + std::to_string(q.view_count) + " views)");
      if (seen[v]) fail(GAZE_ERROR_INVALID_ARGUMENT, "visited lists view " + std::to_string(v) + " twice");
      seen[v] = true;
   }
   check_intrinsics(q.intrinsics, "intrinsics");
   if (q.grasp) {
      check_grasp(*q.grasp, "grasp");
      if (q.contact_quality)
         for (uint32_t i = 0; i < q.grasp->contact_count; ++i)
            if (!std::isfinite(q.contact_quality[i]))
               fail(GAZE_ERROR_INVALID_ARGUMENT, "contact_quality[" + std::to_string(i) + "] is not finite");
   } else if (q.contact_quality) {
      fail(GAZE_ERROR_INVALID_ARGUMENT, "contact_quality is given without a grasp");
   }
}

void evaluate_utility(const ComponentInstance &utility, const gaze_utility_query_t &query, double *scores,
                      uint32_t capacity) {
   if (utility.descriptor().kind != GAZE_KIND_UTILITY)
      fail(GAZE_ERROR_INVALID_ARGUMENT, utility.id() + " is not a utility");
   check_utility_query(query);
   if (query.view_count > 0 && !scores) fail(GAZE_ERROR_INVALID_ARGUMENT, "scores is NULL with view_count > 0");
   if (capacity < query.view_count)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "scores has room for " + std::to_string(capacity) + " values, the set has " +
                                            std::to_string(query.view_count) + " views");

   const auto *table = static_cast<const gaze_utility_t *>(utility.kind_interface());
   const double unset = std::numeric_limits<double>::quiet_NaN();
   for (uint32_t i = 0; i < capacity; ++i) scores[i] = unset;
   uint32_t count = std::numeric_limits<uint32_t>::max();
   MessageBuffer message;
   gaze_status_t status;
   {
      auto guard = utility.call_guard();
      status = call_plugin(utility.id(), "evaluate", [&] {
         return table->evaluate(&utility.component(), &query, scores, capacity, &count, message.get());
      });
   }
   if (status != GAZE_OK)
      fail(known_error(status), utility.id() + ": evaluate failed: " + message.text_or(status_name(status)));
   if (count != query.view_count) {
      std::ostringstream os;
      os << utility.id() << ": evaluate reported " << (count == std::numeric_limits<uint32_t>::max() ? std::string("no count") : std::to_string(count))
         << " scores for " << query.view_count << " views";
      fail(GAZE_ERROR_PLUGIN_FAULT, os.str());
   }
   for (uint32_t i = 0; i < query.view_count; ++i)
      if (!std::isfinite(scores[i])) {
         std::ostringstream os;
         os << utility.id() << ": evaluate returned score " << scores[i] << " for view " << i
            << (std::isnan(scores[i]) ? " (NaN: not written or not a number)" : " (infinite)") << "; scores must be finite";
         fail(GAZE_ERROR_PLUGIN_FAULT, os.str());
      }
}

} // namespace gaze
