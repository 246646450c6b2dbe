#pragma once
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/eval/run_metrics.h"

namespace spinpdr::batch {

/// What became of one run.
struct RunResult {
  std::size_t index = 0;  ///< in the batch
  std::string name;
  bool ok = false;
  /// Not run: its input file is missing and the batch has skip_missing (then !ok, and
  /// `error` says which file). A skipped run is not a failed one.
  bool skipped = false;
  std::string error;         ///< one line naming the file and place, when !ok
  eval::RunMetrics metrics;  ///< metrics.json, when ok
  std::vector<std::string> warnings;
  std::string out_dir;   ///< OUT/<name>
  double seconds = 0.0;  ///< wall time of the run, for progress only
};

/// Where a batch stands, after a run finished.
struct Progress {
  std::size_t done = 0;  ///< runs finished (ok, failed or skipped)
  std::size_t failed = 0;
  std::size_t skipped = 0;
  std::size_t total = 0;      ///< runs this batch (or shard) will run
  std::uint64_t samples = 0;  ///< IMU samples of the runs finished
  double elapsed_s = 0.0;
  bool stopping = false;  ///< a stop was requested: no new runs start
};

struct BatchOptions {
  int jobs = 1;                ///< worker threads (at least 1)
  std::optional<Shard> shard;  ///< only the runs of this shard
  /// Set asynchronously (e.g. by a SIGINT handler): runs not started yet are not started,
  /// running ones finish. nullptr: never.
  const std::atomic<bool>* stop = nullptr;
  /// Called as each run finishes, in the order they finish, one call at a time.
  std::function<void(const RunResult&, const Progress&)> on_finished;
  /// Called for each finished run in batch order (a run waits for those before it), one call
  /// at a time: for output that must not depend on the number of jobs.
  std::function<void(const RunResult&)> on_in_order;
};

struct BatchResult {
  std::size_t total = 0;           ///< runs selected (all, or the shard's)
  std::vector<RunResult> results;  ///< the runs that ran, in batch order
  bool interrupted = false;        ///< stopped before every selected run had started
  std::size_t failed() const;      ///< runs that failed (skipped ones not counted)
  std::size_t skipped() const;     ///< runs skipped for a missing input
};

/// Runs the selected runs of `spec`, each with pipeline::run into `out_dir`/<name>, on
/// `options.jobs` threads. Runs are independent: each writes only its own folder, so outputs
/// do not depend on the number of jobs. A run that throws is recorded with its message and
/// the others go on. With spec.skip_missing, a run whose input file (missing_input) does not
/// exist is recorded as skipped without running. Runs start in batch order, so the runs that ran
/// are always a prefix of the selection.
BatchResult run_batch(const BatchSpec& spec, const std::string& out_dir,
                      const BatchOptions& options);

}  // namespace spinpdr::batch
