#pragma once
// For the tests that render through `osteon view`: they need an X display (Xvfb
// in CI). Without one they skip, except when CI is set: then they fail loudly.

#include <cstdlib>

#include <gtest/gtest.h>

#define OSTEON_REQUIRE_DISPLAY()                                                        \
  if (!std::getenv("DISPLAY")) {                                                        \
    if (std::getenv("CI")) FAIL() << "no X display for the render test, and CI is set"; \
    GTEST_SKIP() << "no X display (run under xvfb-run)";                                \
  }
