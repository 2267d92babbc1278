#pragma once
// Summary statistics of measured values (Dice over a population, timings in the benches).

#include <vector>

namespace osteon {

// The p-th percentile (0–100, linear between ranks) of `values`; 0 when empty.
double percentile(std::vector<double> values, double p);

}  // namespace osteon
