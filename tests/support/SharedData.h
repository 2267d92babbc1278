#pragma once
// The read-only shared data sets beside the checkout (../shared/data).

#include <filesystem>
#include <optional>

namespace osteon::test {

// The real CT series folder, or nullopt when it is not there.
std::optional<std::filesystem::path> realCtFolder();

// The real 3 mm CT with reference labels, or nullopt when it is not there.
std::optional<std::filesystem::path> referenceLabelsFolder();

// The 30 head-and-neck CTs with mandible contours, or nullopt when they are not there.
std::optional<std::filesystem::path> mandiblePopulationFolder();

// The 3-slice 0.81 mm vertebra with its hand label, or nullopt when it is not there.
std::optional<std::filesystem::path> labelledVertebraFolder();

// In a test body: binds `var` to the folder `finder()` returns; skips when it is
// missing, but fails when the CI environment variable is set, so CI never passes
// by skipping.
#define OSTEON_REQUIRE_SHARED_FOLDER(var, finder, what)                                          \
  const auto var##_optional = finder();                                                          \
  if (!var##_optional) {                                                                         \
    if (std::getenv("CI")) FAIL() << "the " what " in ../shared/data is missing, and CI is set"; \
    GTEST_SKIP() << "the " what " in ../shared/data is not here";                                \
  }                                                                                              \
  const std::filesystem::path var = *var##_optional

#define OSTEON_REQUIRE_REAL_CT(var) OSTEON_REQUIRE_SHARED_FOLDER(var, ::osteon::test::realCtFolder, "real CT")
#define OSTEON_REQUIRE_REFERENCE_CT(var) \
  OSTEON_REQUIRE_SHARED_FOLDER(var, ::osteon::test::referenceLabelsFolder, "reference-label CT")

}  // namespace osteon::test
