#pragma once
// Test-only helpers for the fit/ tests: standard normal deviates from gr::Rng
// (stream TestData) by the Box-Muller transform, and a check that a call throws
// gr::InputError whose message says what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <source_location>
#include <string>

#include "common/errors.hpp"
#include "common/rng.hpp"

namespace gr::fit::testing {

// One standard normal deviate: sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1] so
// that the logarithm is finite. (The sine partner is dropped: simpler, and the
// draws stay independent.)
inline double gaussian(Rng& rng) {
  const double u1 = 1.0 - rng.uniform();
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Runs f, which must throw gr::InputError with `needle` in its message.
// Failures are reported at the caller's line.
template <class F>
void expect_input_error(F&& f, const std::string& needle,
                        std::source_location where = std::source_location::current()) {
  const ::testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()), "expect_input_error");
  try {
    f();
    ADD_FAILURE() << "expected gr::InputError containing \"" << needle << "\", nothing was thrown";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message \"" << e.what() << "\" does not contain \"" << needle << "\"";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected gr::InputError containing \"" << needle << "\", got another exception: " << e.what();
  }
}

}  // namespace gr::fit::testing
