#pragma once
/// @file test_support.h
/// @brief Expect a gaze::Error with a status and message fragments; build simple view sets.

#include "core/common/error.h"

#include <gaze/types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

namespace gaze::test {

/// @brief Runs `body`; passes when it throws gaze::Error with `status` and every fragment in its message.
template <class Body>
::testing::AssertionResult throws_error(gaze_status_t status, std::initializer_list<const char *> fragments, Body &&body) {
   try {
      body();
   } catch (const Error &e) {
      if (e.status() != status)
         return ::testing::AssertionFailure() << "status " << status_name(e.status()) << ", expected " << status_name(status)
                                              << ": " << e.what();
      for (const char *fragment : fragments)
         if (std::string(e.what()).find(fragment) == std::string::npos)
            return ::testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << e.what();
      return ::testing::AssertionSuccess();
   }
   return ::testing::AssertionFailure() << "no gaze::Error thrown";
}

/// @brief `count` views on a circle of radius 0.5 m at height 0.4 m, yawed about z.
inline std::vector<gaze_view_t> circle_views(uint32_t count) {
   std::vector<gaze_view_t> views(count);
   for (uint32_t i = 0; i < count; ++i) {
      const double a = 2 * M_PI * i / count;
      views[i].index = i;
      views[i].pose.position = {0.5 * std::cos(a), 0.5 * std::sin(a), 0.4};
      views[i].pose.orientation = {0, 0, std::sin(a / 2), std::cos(a / 2)};
   }
   return views;
}

} // namespace gaze::test
