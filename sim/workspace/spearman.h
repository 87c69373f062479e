#pragma once
// Spearman's rank correlation: the Pearson correlation of the ranks, tied values sharing
// the mean of the ranks they span ("fractional ranking").

#include <vector>

namespace mrms::workspace {

// Ranks 1..n of x, ties averaged (e.g. {10, 20, 20, 30} -> {1, 2.5, 2.5, 4}).
std::vector<double> fractional_ranks(const std::vector<double>& x);

// Spearman rho in [-1, 1]. Throws std::invalid_argument for different lengths, fewer than
// 2 values or non-finite values; returns NaN when either side is constant (rho undefined).
double spearman_rho(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace mrms::workspace
