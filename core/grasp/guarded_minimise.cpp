#include "core/grasp/guarded_minimise.h"

#include "core/common/error.h"

#include <nlopt.h>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>

namespace gaze {

namespace {

/// The state the C callback shares with minimise(): the user's objective and what it did.
struct Guard {
   const Objective *objective = nullptr;
   nlopt_opt opt = nullptr;
   const MinimiseOptions *options = nullptr;
   std::vector<double> scratch;
   std::vector<double> best_x;
   double best_f = std::numeric_limits<double>::quiet_NaN();
   int evaluations = 0;
   int non_finite = 0;
   bool budget_spent = false;           // a call arrived after maxeval evaluations
   bool stopped_on_non_finite = false;
   bool threw = false;
   std::string exception_message;
   double non_finite_value = 0.0;
   std::vector<double> non_finite_x;
};

/// What NLopt sees after the guard decided to stop: large, finite, never better than a real value.
constexpr double kStopValue = std::numeric_limits<double>::max();

double guarded_objective(unsigned n, const double *x, double *gradient, void *data) noexcept {
   Guard &g = *static_cast<Guard *>(data);
   if (gradient) {
      // Derivative-free algorithms only are accepted; a gradient request is an NLopt surprise.
      for (unsigned i = 0; i < n; ++i) gradient[i] = 0.0;
   }
   if (g.stopped_on_non_finite || g.threw || g.budget_spent) return kStopValue;
   if (g.evaluations >= g.options->maxeval) {
      g.budget_spent = true;
      nlopt_force_stop(g.opt);
      return kStopValue;
   }
   g.scratch.assign(x, x + n);
   double f;
   ++g.evaluations;
   try {
      f = (*g.objective)(g.scratch);
   } catch (const std::exception &e) {
      g.threw = true;
      try {
         g.exception_message = e.what();
      } catch (...) {  // no memory for the message: the status still says what happened
      }
      nlopt_force_stop(g.opt);
      return kStopValue;
   } catch (...) {
      g.threw = true;
      g.exception_message.clear();  // minimise() names it: no allocation in the callback
      nlopt_force_stop(g.opt);
      return kStopValue;
   }
   if (!std::isfinite(f)) {
      ++g.non_finite;
      if (g.options->non_finite == NonFinitePolicy::penalise) return g.options->penalty;
      g.stopped_on_non_finite = true;
      g.non_finite_value = f;
      g.non_finite_x = g.scratch;
      nlopt_force_stop(g.opt);
      return kStopValue;
   }
   if (!(f >= g.best_f)) {  // also true while best_f is NaN
      g.best_f = f;
      g.best_x = g.scratch;
   }
   return f;
}

/// The algorithm for `name` (option `field`), refusing unknown and gradient-based ones.
nlopt_algorithm derivative_free_algorithm(const std::string &name, const char *field) {
   const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
   if (static_cast<int>(a) < 0 || a >= NLOPT_NUM_ALGORITHMS)
      fail(GAZE_ERROR_CONFIG, std::string(field) + ": unknown NLopt algorithm \"" + name +
                                  "\" (a name such as LN_BOBYQA, without the NLOPT_ prefix)");
   if (name.rfind("LD_", 0) == 0 || name.rfind("GD_", 0) == 0)
      fail(GAZE_ERROR_CONFIG, std::string(field) + ": \"" + name + "\" needs gradients; the objective has none (use an LN_ or GN_ algorithm)");
   return a;
}

void check_options(const MinimiseOptions &o) {
   if (o.maxeval <= 0) fail(GAZE_ERROR_CONFIG, "maxeval: " + std::to_string(o.maxeval) + " must be > 0");
   if (!(std::isfinite(o.maxtime) && o.maxtime > 0))
      fail(GAZE_ERROR_CONFIG, "maxtime: " + std::to_string(o.maxtime) + " must be finite and > 0 seconds");
   if (!(std::isfinite(o.ftol_rel) && o.ftol_rel >= 0)) fail(GAZE_ERROR_CONFIG, "ftol_rel: must be finite and ≥ 0");
   if (!(std::isfinite(o.xtol_rel) && o.xtol_rel >= 0)) fail(GAZE_ERROR_CONFIG, "xtol_rel: must be finite and ≥ 0");
   if (!std::isfinite(o.penalty)) fail(GAZE_ERROR_CONFIG, "penalty: must be finite");
}

void check_vector(const std::vector<double> &v, const char *name) {
   for (size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
         fail(GAZE_ERROR_INVALID_ARGUMENT, std::string(name) + "[" + std::to_string(i) + "] is not finite");
}

void check_problem(const Objective &objective, const std::vector<double> &x0, const std::vector<double> &lower,
                   const std::vector<double> &upper) {
   if (!objective) fail(GAZE_ERROR_INVALID_ARGUMENT, "objective is empty");
   if (x0.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, "x0 is empty");
   if (lower.size() != x0.size() || upper.size() != x0.size())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "sizes differ: x0 " + std::to_string(x0.size()) + ", lower " +
                                            std::to_string(lower.size()) + ", upper " + std::to_string(upper.size()));
   check_vector(x0, "x0");
   check_vector(lower, "lower");
   check_vector(upper, "upper");
   for (size_t i = 0; i < x0.size(); ++i) {
      const std::string at = "[" + std::to_string(i) + "]";
      if (lower[i] > upper[i]) {
         std::ostringstream os;
         os << "lower" << at << " = " << lower[i] << " exceeds upper" << at << " = " << upper[i];
         fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
      }
      if (x0[i] < lower[i] || x0[i] > upper[i]) {
         std::ostringstream os;
         os << "x0" << at << " = " << x0[i] << " lies outside [" << lower[i] << ", " << upper[i] << "]";
         fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
      }
   }
}

using OptHandle = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

/// Stopping rules shared by the main and the local optimiser.
void set_tolerances(nlopt_opt opt, const MinimiseOptions &o) {
   if (o.ftol_rel > 0) nlopt_set_ftol_rel(opt, o.ftol_rel);
   if (o.xtol_rel > 0) nlopt_set_xtol_rel(opt, o.xtol_rel);
}

std::string vector_text(const std::vector<double> &v) {
   std::ostringstream os;
   os.precision(17);
   os << "(";
   for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
   os << ")";
   return os.str();
}

} // namespace

const char *minimise_status_name(MinimiseStatus status) noexcept {
   switch (status) {
   case MinimiseStatus::converged: return "converged";
   case MinimiseStatus::max_evaluations: return "max_evaluations";
   case MinimiseStatus::max_time: return "max_time";
   case MinimiseStatus::roundoff_limited: return "roundoff_limited";
   case MinimiseStatus::non_finite_objective: return "non_finite_objective";
   case MinimiseStatus::objective_threw: return "objective_threw";
   case MinimiseStatus::optimiser_failed: return "optimiser_failed";
   }
   return "unknown";
}

bool MinimiseResult::usable() const noexcept {
   return (status == MinimiseStatus::converged || status == MinimiseStatus::max_evaluations ||
           status == MinimiseStatus::max_time || status == MinimiseStatus::roundoff_limited) &&
          std::isfinite(f);
}

MinimiseResult minimise(const Objective &objective, const std::vector<double> &x0, const std::vector<double> &lower,
                        const std::vector<double> &upper, const MinimiseOptions &options) {
   check_options(options);
   const nlopt_algorithm algorithm = derivative_free_algorithm(options.algorithm, "algorithm");
   const bool has_local = !options.local_algorithm.empty();
   const nlopt_algorithm local = has_local ? derivative_free_algorithm(options.local_algorithm, "local_algorithm") : algorithm;
   check_problem(objective, x0, lower, upper);

   const unsigned n = static_cast<unsigned>(x0.size());
   OptHandle opt(nlopt_create(algorithm, n), &nlopt_destroy);
   if (!opt) fail(GAZE_ERROR_OUT_OF_MEMORY, "NLopt could not create an optimiser for " + options.algorithm);
   Guard guard;
   guard.objective = &objective;
   guard.opt = opt.get();
   guard.options = &options;
   // The callback is noexcept: its copies of x reuse this capacity and never allocate.
   guard.scratch.reserve(n);
   guard.best_x.reserve(n);
   guard.non_finite_x.reserve(n);

   // Each setter fails only on invalid arguments, which the checks above exclude; a failure is
   // still reported, never ignored.
   const auto require = [&](nlopt_result r, const char *what) {
      if (r < 0) {
         const char *message = nlopt_get_errmsg(opt.get());
         fail(GAZE_ERROR_CONFIG, std::string("NLopt refused ") + what + ": " + (message ? message : nlopt_result_to_string(r)));
      }
   };
   require(nlopt_set_min_objective(opt.get(), &guarded_objective, &guard), "the objective");
   require(nlopt_set_lower_bounds(opt.get(), lower.data()), "the lower bounds");
   require(nlopt_set_upper_bounds(opt.get(), upper.data()), "the upper bounds");
   require(nlopt_set_maxeval(opt.get(), options.maxeval), "maxeval");
   require(nlopt_set_maxtime(opt.get(), options.maxtime), "maxtime");
   set_tolerances(opt.get(), options);
   if (options.population > 0) require(nlopt_set_population(opt.get(), options.population), "population");
   if (has_local) {
      OptHandle local_opt(nlopt_create(local, n), &nlopt_destroy);
      if (!local_opt) fail(GAZE_ERROR_OUT_OF_MEMORY, "NLopt could not create a local optimiser");
      set_tolerances(local_opt.get(), options);
      require(nlopt_set_local_optimizer(opt.get(), local_opt.get()), "local_algorithm");  // copies it
   }

   std::vector<double> x = x0;
   double f = 0.0;
   nlopt_srand(options.seed);
   const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);

   MinimiseResult result;
   result.evaluations = guard.evaluations;
   result.non_finite_evaluations = guard.non_finite;
   result.nlopt_code = static_cast<int>(code);
   result.x = guard.best_x.empty() ? x0 : guard.best_x;
   result.f = guard.best_f;
   std::ostringstream reason;
   if (guard.threw) {
      result.status = MinimiseStatus::objective_threw;
      reason << "the objective threw at evaluation " << guard.evaluations << ": "
             << (guard.exception_message.empty() ? "an exception not derived from std::exception (or no memory for its message)"
                                                 : guard.exception_message);
   } else if (guard.stopped_on_non_finite) {
      result.status = MinimiseStatus::non_finite_objective;
      reason << "the objective returned " << guard.non_finite_value << " at evaluation " << guard.evaluations
             << ", x = " << vector_text(guard.non_finite_x);
   } else if (guard.budget_spent || code == NLOPT_MAXEVAL_REACHED) {
      result.status = MinimiseStatus::max_evaluations;
      reason << "maxeval = " << options.maxeval << " evaluations spent";
   } else if (code == NLOPT_MAXTIME_REACHED) {
      result.status = MinimiseStatus::max_time;
      reason << "maxtime = " << options.maxtime << " s elapsed after " << guard.evaluations << " evaluations";
   } else if (code == NLOPT_ROUNDOFF_LIMITED) {
      // NLopt's documentation: the result is typically still useful; the status says so.
      result.status = MinimiseStatus::roundoff_limited;
      reason << "roundoff limited progress after " << guard.evaluations << " evaluations";
   } else if (code > 0) {
      result.status = MinimiseStatus::converged;
      reason << nlopt_result_to_string(code) << " after " << guard.evaluations << " evaluations";
   } else {
      result.status = MinimiseStatus::optimiser_failed;
      const char *message = nlopt_get_errmsg(opt.get());
      reason << "NLopt " << nlopt_result_to_string(code) << (message ? std::string(": ") + message : std::string());
   }
   if (!std::isfinite(result.f) && result.status != MinimiseStatus::objective_threw &&
       result.status != MinimiseStatus::optimiser_failed) {
      // Only penalised non-finite values were seen: whatever NLopt's code, there is no result.
      result.status = MinimiseStatus::non_finite_objective;
      reason << "; no evaluation was finite";
   }
   if (guard.non_finite > 0 && options.non_finite == NonFinitePolicy::penalise)
      reason << "; " << guard.non_finite << " non-finite value(s) penalised";
   result.reason = reason.str();
   return result;
}

} // namespace gaze
