// The conditions a campaign's times were measured under: how busy the machine was and how fast
// it ran a fixed reference workload, through the run, so that two result sets' times are
// compared only when they were measured alike (report/compare.hpp).
//
// Contract:
// - A ConditionsMonitor runs beside the trials of one call of run_campaign. Every
//   kSampleSeconds it reads /proc/loadavg (the 1-minute load average), the aggregate "cpu" line
//   of /proc/stat (busy and steal ticks of all cores) and its procs_running (threads running or
//   ready to run), and this process's CPU time (getrusage):
//   the CPU time that other processes took is the machine's busy time less ours. Every
//   kBlockSeconds, and when the monitor stops, it closes a block with a calibration.
// - A calibration times two fixed workloads, each kCalibrationRepeats times (the median is
//   kept), in the CPU time of the monitor's thread (its wall time would count the waits for a
//   core that the campaign's own workers cause): kArithmeticSteps steps of a dependent
//   floating-point recurrence (the CPU alone), and kObjectiveEvaluations evaluations of
//   robot-apr20-case1 at Table 2's design (the flagship objective: arithmetic, trigonometry and
//   memory as trials use them). The first calibration runs when the monitor starts, before any
//   trial, and is the start of block 0; the last runs after the trials. Both see a quieter machine
//   than the trials do (the other workers are idle: measured here, the robot workload ran 1.45
//   times faster then), so a block's own `calibration` is one taken while trials ran, where there
//   is one.
// - Blocks are numbered on from those already in the output folder, so a resumed campaign's
//   blocks follow its earlier ones; each trial records the block that was open when it started.
// - Where /proc cannot be read (another OS), the load fields are NaN (null in JSON) and the
//   calibrations are still measured.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace gfo::campaign {

inline constexpr double kSampleSeconds = 0.5;
inline constexpr double kBlockSeconds = 5.0;
inline constexpr int kCalibrationRepeats = 3;
inline constexpr std::uint64_t kArithmeticSteps = 6'000'000;
inline constexpr std::uint64_t kObjectiveEvaluations = 8000;

// CPU seconds of the two reference workloads (medians of kCalibrationRepeats).
struct Calibration {
  double arithmetic_seconds = 0.0;
  double objective_seconds = 0.0;
  bool operator==(const Calibration&) const = default;
};

// Times the reference workloads now, in the calling thread.
Calibration calibrate();

struct ConditionsBlock {
  std::size_t index = 0;
  std::size_t run = 0;         // 0 for the first call of run into the folder, 1 the next...
  double start_seconds = 0.0;  // since that call started
  double end_seconds = 0.0;
  double load_average = 0.0;  // mean of the 1-minute load averages sampled in the block
  double other_cpu = 0.0;     // cores busy with other processes, mean over the block
  double steal = 0.0;         // cores stolen by the hypervisor, mean over the block
  // Threads running or ready to run (/proc/stat's procs_running, the monitor's own included),
  // mean of the samples: how many took turns on the cores, whatever they did with them.
  double runnable = 0.0;
  Calibration calibration_start;  // at the block's start (the previous block's end)
  Calibration calibration_end;    // at its end
  // The block's speed: the calibration taken while its trials ran. calibration_end for a
  // block closed on time; for the last block, closed once the trials are done (the machine is
  // quieter then), calibration_start.
  Calibration calibration;
  bool operator==(const ConditionsBlock&) const = default;

  // calibration's objective workload.
  double calibration_seconds() const { return calibration.objective_seconds; }
};

// The conditions of a result set: its blocks in order, and a summary over them.
struct Conditions {
  std::vector<ConditionsBlock> blocks;
  bool operator==(const Conditions&) const = default;
  bool empty() const { return blocks.empty(); }
};

// Over a set of blocks: medians of the calibrations, and means of the load weighted by the
// blocks' durations.
struct ConditionsSummary {
  std::size_t blocks = 0;
  double duration_seconds = 0.0;
  double calibration_seconds = 0.0;  // median of the blocks' objective calibrations
  double arithmetic_seconds = 0.0;   // median of the blocks' arithmetic calibrations
  double calibration_spread = 0.0;   // largest / smallest objective calibration
  double load_average = 0.0;
  double other_cpu = 0.0;
  double steal = 0.0;
  double runnable = 0.0;
};

// `indices`: the blocks to summarise (each at most once); empty: all of them.
ConditionsSummary summarize(const Conditions& conditions,
                            const std::vector<std::size_t>& indices = {});

nlohmann::json to_json(const ConditionsBlock& block);
ConditionsBlock conditions_block_from_json(const nlohmann::json& json);
nlohmann::json to_json(const ConditionsSummary& summary);
nlohmann::json to_json(const Conditions& conditions);
// Throws std::invalid_argument naming the bad field.
Conditions conditions_from_json(const nlohmann::json& json);

// Samples the machine in a thread of its own and hands each closed block to `on_block` (from
// that thread). The first calibration runs in the constructor; the destructor closes the last
// block.
class ConditionsMonitor {
 public:
  ConditionsMonitor(std::size_t first_index, std::size_t run,
                    std::function<void(const ConditionsBlock&)> on_block);
  ~ConditionsMonitor();
  ConditionsMonitor(const ConditionsMonitor&) = delete;
  ConditionsMonitor& operator=(const ConditionsMonitor&) = delete;

  // The block open now: the one a trial starting now belongs to.
  std::size_t current_block() const { return current_.load(); }

 private:
  void loop();

  std::function<void(const ConditionsBlock&)> on_block_;
  std::atomic<std::size_t> current_;
  std::size_t run_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  Calibration first_calibration_;
  std::thread thread_;
};

}  // namespace gfo::campaign
