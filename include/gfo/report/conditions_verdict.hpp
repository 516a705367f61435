// Whether two sets of times were measured under the same conditions (campaign/conditions.hpp):
// the rules compare applies to a result set as a whole and to each (problem, solver) pair's
// own blocks before it tests a time measure.
//
// Times are not comparable when:
// - either side has no recorded conditions (a result set written before they were recorded);
// - the calibrations differ: NEW's median of either reference workload is more than
//   time_ratio times BASE's, or less than 1 / time_ratio times (the machine ran the same work
//   at another speed, so a time ratio that large says nothing about the code);
// - with `steady` (a pair's own blocks, a few seconds of the run): either side's objective
//   calibration varied by more than time_ratio within them (the machine's speed changed while
//   the pair ran: a difference cannot be told from the weather). A whole run's calibrations
//   may drift more; its pairs are judged by their own blocks;
// - other processes took clearly different CPU: the mean cores they kept busy differ by more
//   than kOtherCpuDifference;
// - the hypervisor stole clearly different CPU: more than kStealDifference cores apart.
// A figure that could not be read (NaN: no /proc) is left out of its rule.
#pragma once

#include <string>
#include <vector>

#include <gfo/campaign/conditions.hpp>

namespace gfo::report {

inline constexpr double kOtherCpuDifference = 0.25;  // cores
inline constexpr double kStealDifference = 0.1;      // cores

// Why times measured under `base` and `next` are not comparable, one reason a line; empty when
// they are.
std::vector<std::string> conditions_differences(const campaign::ConditionsSummary& base,
                                                const campaign::ConditionsSummary& next,
                                                double time_ratio, bool steady);

}  // namespace gfo::report
