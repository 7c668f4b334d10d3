#include "core/world/occupancy_math.h"

#include "core/common/error.h"

#include <sstream>

namespace gaze {

namespace {

/// Names `what.field = value` and why it is refused.
[[noreturn]] void refuse(const std::string &what, const char *field, double value, const char *why) {
   std::ostringstream os;
   os.precision(17);
   os << what << "." << field << " = " << value << ": " << why;
   fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
}

void check_open_probability(const std::string &what, const char *field, double p) {
   // Written so that NaN fails too.
   if (!(p > 0.0 && p < 1.0)) refuse(what, field, p, "must be a probability strictly between 0 and 1");
}

void check_closed_probability(const std::string &what, const char *field, double p) {
   if (!(p >= 0.0 && p <= 1.0)) refuse(what, field, p, "must be a probability in [0, 1]");
}

} // namespace

void check_sensor_model(const SensorModel &m, const std::string &what) {
   check_open_probability(what, "prob_hit", m.prob_hit);
   check_open_probability(what, "prob_miss", m.prob_miss);
   check_open_probability(what, "clamping_min", m.clamping_min);
   check_open_probability(what, "clamping_max", m.clamping_max);
   check_open_probability(what, "occupancy_threshold", m.occupancy_threshold);
   // Eq. 9 needs L_occ > 0 > L_miss: otherwise a hit would not raise the occupancy, nor a miss lower it.
   if (!(m.prob_hit > 0.5)) refuse(what, "prob_hit", m.prob_hit, "must exceed 0.5 (a hit raises the occupancy)");
   if (!(m.prob_miss < 0.5)) refuse(what, "prob_miss", m.prob_miss, "must be below 0.5 (a miss lowers the occupancy)");
   if (!(m.clamping_min < m.clamping_max)) {
      std::ostringstream os;
      os.precision(17);
      os << what << ".clamping_min = " << m.clamping_min << " must be less than " << what
         << ".clamping_max = " << m.clamping_max;
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
}

void check_collision_parameters(const CollisionParameters &parameters, const std::string &what) {
   if (parameters.model != CollisionModel::literal && parameters.model != CollisionModel::classified) {
      std::ostringstream os;
      os << what << ".model = " << static_cast<int>(parameters.model) << ": must be literal or classified";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   check_closed_probability(what, "p_free", parameters.p_free);
   check_closed_probability(what, "p_unknown", parameters.p_unknown);
}

const char *collision_model_name(CollisionModel model) noexcept {
   switch (model) {
   case CollisionModel::literal: return "literal";
   case CollisionModel::classified: return "classified";
   }
   return "unknown";
}

namespace {
const CollisionParameters &checked(const CollisionParameters &parameters) {
   check_collision_parameters(parameters);
   return parameters;
}
} // namespace

CollisionTerms::CollisionTerms(const CollisionParameters &parameters)
    : log_free_free(log_free_probability(checked(parameters).p_free)),
      log_free_unknown(log_free_probability(parameters.p_unknown)) {}

} // namespace gaze
