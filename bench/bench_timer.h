#pragma once
/// @file bench_timer.h
/// @brief Median wall time of repeated runs and the BENCH line every benchmark ends with.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace gaze::bench {

/// @brief Median milliseconds of `repetitions` runs of `body`, each run `inner` calls.
template <class Body>
double median_ms(int repetitions, int inner, Body &&body) {
   std::vector<double> samples;
   for (int r = 0; r < repetitions; ++r) {
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < inner; ++i) body();
      const auto stop = std::chrono::steady_clock::now();
      samples.push_back(std::chrono::duration<double, std::milli>(stop - start).count() / inner);
   }
   std::sort(samples.begin(), samples.end());
   return samples[samples.size() / 2];
}

/// @brief Prints the figure: ratio = baseline / ours, so > 1 means ours is faster.
inline void print_bench(const char *name, double ours_ms, double baseline_ms) {
   std::printf("BENCH %s ratio=%.3f ours_ms=%.6f baseline_ms=%.6f\n", name, baseline_ms / ours_ms, ours_ms, baseline_ms);
   std::fflush(stdout);
}

} // namespace gaze::bench
