#include <gfo/report/conditions_verdict.hpp>

#include <cmath>
#include <utility>

#include <gfo/report/value_format.hpp>

namespace gfo::report {

namespace {

std::string milliseconds(double seconds) {
  return format_value(seconds * 1000.0, 3) + " ms";
}

std::string cores(double value) {
  return format_value(value, 2) + (std::fabs(value - 1.0) < 1e-12 ? " core" : " cores");
}

}  // namespace

std::vector<std::string> conditions_differences(const campaign::ConditionsSummary& base,
                                                const campaign::ConditionsSummary& next,
                                                double time_ratio, ConditionsScope scope) {
  std::vector<std::string> reasons;
  if (base.blocks == 0) reasons.push_back("BASE has no recorded conditions");
  if (next.blocks == 0) reasons.push_back("NEW has no recorded conditions");
  if (!reasons.empty()) return reasons;

  const auto calibration = [&](const char* name, double b, double n) {
    if (!(b > 0) || !(n > 0)) return;
    const double ratio = n / b;
    if (ratio > time_ratio || ratio < 1.0 / time_ratio)
      reasons.push_back(std::string("the ") + name + " calibration took " + format_value(ratio, 3) +
                        " times as long in NEW (" + milliseconds(n) + ") as in BASE (" +
                        milliseconds(b) + "), beyond the time ratio " +
                        format_value(time_ratio, 3));
  };
  if (scope == ConditionsScope::whole_sets) {
    calibration("objective", base.calibration_seconds, next.calibration_seconds);
    calibration("arithmetic", base.arithmetic_seconds, next.arithmetic_seconds);
    for (const auto& [side, spread] :
         {std::pair{"BASE", base.calibration_spread}, std::pair{"NEW", next.calibration_spread}})
      if (std::isfinite(spread) && spread > time_ratio)
        reasons.push_back(std::string(side) + "'s calibration varied " + format_value(spread, 3) +
                          "-fold within its run, beyond the time ratio " +
                          format_value(time_ratio, 3) +
                          ": the machine's speed changes more than the differences to be found");
  }

  const auto load = [&](const char* what, double b, double n, double limit) {
    if (!std::isfinite(b) || !std::isfinite(n) || !(std::fabs(n - b) > limit)) return;
    reasons.push_back(std::string(what) + " " + cores(n) + " in NEW and " + cores(b) +
                      " in BASE, apart by more than " + cores(limit));
  };
  load("other processes kept busy", base.other_cpu, next.other_cpu, kOtherCpuDifference);
  load("the hypervisor stole", base.steal, next.steal, kStealDifference);
  if (std::isfinite(base.runnable) && std::isfinite(next.runnable) &&
      std::fabs(next.runnable - base.runnable) > kRunnableDifference)
    reasons.push_back("threads running or ready to run averaged " + format_value(next.runnable, 3) +
                      " in NEW and " + format_value(base.runnable, 3) +
                      " in BASE, apart by more than " + format_value(kRunnableDifference, 3) +
                      ": the trials took turns on the cores with more or fewer others");
  return reasons;
}

}  // namespace gfo::report
