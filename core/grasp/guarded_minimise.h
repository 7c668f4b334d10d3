#pragma once
/// @file guarded_minimise.h
/// @brief Bounded derivative-free minimisation with NLopt, guarded so that a NaN or an exception of
/// the objective never passes as success (RELIABILITY.md, NLopt 2.7.1: Nelder–Mead and Subplex
/// return a success code with f = NaN) and every run is reproducible and bounded.
///
/// Contract (docs/grasp-quality.md):
/// - The objective is called with x inside [lower, upper]. Its value must be finite. On a NaN or
///   ±∞ the run stops (NonFinitePolicy::stop, status non_finite_objective) or the value is replaced
///   by `penalty` and counted (NonFinitePolicy::penalise); NLopt never sees the non-finite value.
/// - An exception thrown by the objective stops the run: status objective_threw, `reason` holds
///   its what(). Nothing propagates through NLopt's C code.
/// - maxeval and maxtime are always set (both required > 0), and the objective is never called
///   more than maxeval times whatever the algorithm does.
/// - nlopt_srand(seed) is called in the calling thread before each run (NLopt's generator is
///   thread-local), so a stochastic algorithm gives the same result for the same seed.
/// - The result's x and f are the best finite evaluation the wrapper saw, whatever NLopt returned.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gaze {

/// @brief Why a run ended.
enum class MinimiseStatus {
   converged,             ///< NLopt met ftol / xtol / stopval (a success code)
   max_evaluations,       ///< maxeval evaluations spent
   max_time,              ///< maxtime elapsed
   roundoff_limited,      ///< NLopt stopped because roundoff limited progress (its result is still usable)
   non_finite_objective,  ///< the objective returned NaN or ±∞ (NonFinitePolicy::stop)
   objective_threw,       ///< the objective threw; `reason` has its message
   optimiser_failed       ///< NLopt reported a failure (roundoff, invalid arguments, out of memory)
};

/// @brief "converged", "max_evaluations", … (the enumerator's name).
const char *minimise_status_name(MinimiseStatus status) noexcept;

/// @brief What a non-finite objective value does.
enum class NonFinitePolicy {
   stop,     ///< end the run with non_finite_objective
   penalise  ///< pass `penalty` to NLopt instead and count it (RELIABILITY.md's "large penalty")
};

/// @brief The options of minimise().
struct MinimiseOptions {
   /// @brief A derivative-free NLopt algorithm by its name without the NLOPT_ prefix ("LN_BOBYQA",
   /// "LN_NELDERMEAD", "LN_SBPLX", "LN_COBYLA", "GN_CRS2_LM", "GN_ISRES", "GN_DIRECT_L", "G_MLSL_LDS", …).
   std::string algorithm = "LN_BOBYQA";
   /// @brief The local algorithm for those that need one (G_MLSL, G_MLSL_LDS, AUGLAG): a
   /// derivative-free name, or empty for none. It stops at ftol_rel / xtol_rel.
   std::string local_algorithm;
   int maxeval = 1000;           ///< > 0: evaluations of the objective at most
   double maxtime = 10.0;        ///< > 0, seconds of wall time
   double ftol_rel = 1e-8;       ///< ≥ 0, relative change of f that counts as converged (0: off)
   double xtol_rel = 0.0;        ///< ≥ 0, likewise for x (0: off)
   uint32_t seed = 1;            ///< nlopt_srand() before the run
   unsigned population = 0;      ///< stochastic population size, 0: NLopt's default
   NonFinitePolicy non_finite = NonFinitePolicy::stop;
   double penalty = 1e30;        ///< finite; the value NLopt sees for a non-finite f when penalising
};

/// @brief The outcome of minimise().
struct MinimiseResult {
   std::vector<double> x;        ///< best finite evaluation's point; x0 when there was none
   double f = 0.0;               ///< its value; NaN when no evaluation was finite
   int evaluations = 0;          ///< calls of the objective
   int non_finite_evaluations = 0;  ///< of these, non-finite values (stopped on or penalised)
   MinimiseStatus status = MinimiseStatus::optimiser_failed;
   int nlopt_code = 0;           ///< NLopt's nlopt_result
   std::string reason;           ///< what ended the run, in words

   /// @brief Whether x and f are a finite evaluated point of a run that ended by a stopping rule
   /// (converged, max_evaluations, max_time or roundoff_limited).
   bool usable() const noexcept;
};

/// @brief f(x); x has the problem's dimension.
using Objective = std::function<double(const std::vector<double> &x)>;

/// @brief Minimises `objective` over the box [lower, upper] from `x0`.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT naming the vector and index when x0, lower and upper
/// differ in size or are empty, a value is not finite, lower > upper, or x0 lies outside the bounds
/// (refused, not clamped: an out-of-bounds start is the caller's error, and clamping would hide it);
/// GAZE_ERROR_CONFIG naming the option for an unknown or gradient-based algorithm, maxeval ≤ 0,
/// maxtime ≤ 0 or not finite, negative tolerances or a non-finite penalty; GAZE_ERROR_INVALID_ARGUMENT
/// for an empty objective. [thread-safe] (one NLopt object per call; the seed is thread-local)
MinimiseResult minimise(const Objective &objective, const std::vector<double> &x0, const std::vector<double> &lower,
                        const std::vector<double> &upper, const MinimiseOptions &options = {});

} // namespace gaze
