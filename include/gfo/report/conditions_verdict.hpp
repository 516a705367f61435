// Whether two sets of times were measured under the same conditions (campaign/conditions.hpp):
// the rules compare applies to a result set as a whole and to each (problem, solver) pair's
// own blocks before it tests a time measure.
//
// Times are not comparable when:
// - either side has no recorded conditions (a result set written before they were recorded);
// - for whole sets: the calibrations differ, NEW's median of either reference workload being
//   more than time_ratio times BASE's, or less than 1 / time_ratio times (the machine ran the
//   same work at another speed, so a time ratio that large says nothing about the code);
// - for whole sets: either set's block calibrations varied by more than time_ratio (largest over
//   smallest) within its run: the machine's speed itself moves by more than the differences to
//   be found, and a pair's few seconds may fall on a fast or a slow stretch (measured on an idle
//   machine of this kind: blocks of 13 and 21 ms within one run, and a pair 1.45 times slower in
//   one run than in another under the same mean conditions). compare-builds, which runs both
//   builds on each trial back to back, is the way to compare times on such a machine;
// - other processes took clearly different CPU: the mean cores they kept busy differ by more
//   than kOtherCpuDifference;
// - the hypervisor stole clearly different CPU: more than kStealDifference cores apart;
// - clearly more or fewer threads took turns on the cores: the mean number running or ready to
//   run more than kRunnableDifference apart (two workers beside one busy process make about 3
//   and the monitor 4, beside two about 5). Other processes' CPU alone cannot tell these apart:
//   the cores are full either way (measured: 0.95 against 1.13 cores, while the trials' share
//   of their wall time fell from 0.63 to 0.39).
// A pair's own blocks (a few seconds of the run) are judged by the load rules only: one block's
// calibration is a few tens of milliseconds of one thread and swings by a quarter on this
// kind of machine as the campaign's own workers come and go (measured: 13 to 21 ms within one
// steady run), while the load figures average the whole block. A figure that could not be read
// (NaN: no /proc) is left out of its rule.
#pragma once

#include <string>
#include <vector>

#include <gfo/campaign/conditions.hpp>

namespace gfo::report {

inline constexpr double kOtherCpuDifference = 0.25;  // cores
inline constexpr double kStealDifference = 0.1;      // cores
inline constexpr double kRunnableDifference = 0.5;   // threads

enum class ConditionsScope { whole_sets, pair };

// Why times measured under `base` and `next` are not comparable, one reason a line; empty when
// they are.
std::vector<std::string> conditions_differences(const campaign::ConditionsSummary& base,
                                                const campaign::ConditionsSummary& next,
                                                double time_ratio, ConditionsScope scope);

}  // namespace gfo::report
