#pragma once
// The read-only shared data sets beside the checkout (../shared/data).

#include <filesystem>
#include <optional>

namespace osteon::test {

// The real CT series folder, or nullopt when it is not there.
std::optional<std::filesystem::path> realCtFolder();

// The real 3 mm CT with reference labels, or nullopt when it is not there.
std::optional<std::filesystem::path> referenceLabelsFolder();

// In a test body: skips when the real CT is missing, but fails when the CI
// environment variable is set, so CI never passes by skipping.
#define OSTEON_REQUIRE_REAL_CT(var)                                                              \
  const auto var##_optional = ::osteon::test::realCtFolder();                                   \
  if (!var##_optional) {                                                                        \
    if (std::getenv("CI")) FAIL() << "the real CT in ../shared/data is missing, and CI is set"; \
    GTEST_SKIP() << "the real CT in ../shared/data is not here";                                \
  }                                                                                             \
  const std::filesystem::path var = *var##_optional

// The same for the 3 mm CT with reference labels.
#define OSTEON_REQUIRE_REFERENCE_CT(var)                                                                   \
  const auto var##_optional = ::osteon::test::referenceLabelsFolder();                                    \
  if (!var##_optional) {                                                                                  \
    if (std::getenv("CI")) FAIL() << "the reference-label CT in ../shared/data is missing, and CI is set"; \
    GTEST_SKIP() << "the reference-label CT in ../shared/data is not here";                               \
  }                                                                                                       \
  const std::filesystem::path var = *var##_optional

}  // namespace osteon::test
