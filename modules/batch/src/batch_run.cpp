#include "spinpdr/batch/batch_run.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "spinpdr/core/errors.h"
#include "spinpdr/pipeline/run.h"

namespace spinpdr::batch {
namespace {

using Clock = std::chrono::steady_clock;

RunResult run_one(const RunSpec& spec, std::size_t index, const std::string& out_dir,
                  bool skip_missing) {
  RunResult r;
  r.index = index;
  r.name = spec.name;
  r.out_dir = out_dir + "/" + spec.name;
  const auto t0 = Clock::now();
  try {
    const auto& cfg = spec.config;
    if (skip_missing) r.error = missing_input(cfg);
    if (!r.error.empty()) {
      r.skipped = true;
    } else {
      auto outcome = pipeline::run(cfg, out_dir);
      r.ok = true;
      r.metrics = std::move(outcome.metrics);
      r.warnings = std::move(outcome.warnings);
      r.out_dir = outcome.out_dir;
    }
  } catch (const std::exception& e) {
    r.error = core::brief_message(e.what());
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

// The state the workers share; every field is guarded by `mutex`.
struct Shared {
  std::mutex mutex;
  std::size_t next = 0;           ///< next position in `selected` to start
  std::size_t next_in_order = 0;  ///< next position to hand to on_in_order
  std::vector<std::optional<RunResult>> slots;
  Progress progress;
};

}  // namespace

std::size_t BatchResult::failed() const {
  std::size_t n = 0;
  for (const auto& r : results) n += !r.ok && !r.skipped;
  return n;
}

std::size_t BatchResult::skipped() const {
  std::size_t n = 0;
  for (const auto& r : results) n += r.skipped;
  return n;
}

BatchResult run_batch(const BatchSpec& spec, const std::string& out_dir,
                      const BatchOptions& options) {
  const auto selected = shard_indices(spec.runs.size(), options.shard);
  Shared shared;
  shared.slots.resize(selected.size());
  shared.progress.total = selected.size();
  const auto t0 = Clock::now();
  const auto stop_requested = [&] {
    return options.stop && options.stop->load(std::memory_order_relaxed);
  };

  const auto worker = [&] {
    for (;;) {
      std::size_t pos = 0;
      {
        std::lock_guard<std::mutex> lock(shared.mutex);
        if (shared.next >= selected.size()) return;
        if (stop_requested()) return;
        pos = shared.next++;
      }
      RunResult r = run_one(spec.runs[selected[pos]], selected[pos], out_dir, spec.skip_missing);
      std::lock_guard<std::mutex> lock(shared.mutex);
      Progress& p = shared.progress;
      ++p.done;
      p.failed += !r.ok && !r.skipped;
      p.skipped += r.skipped;
      if (r.ok) p.samples += r.metrics.samples;
      p.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
      p.stopping = stop_requested();
      if (options.on_finished) options.on_finished(r, p);
      shared.slots[pos] = std::move(r);
      while (shared.next_in_order < selected.size() && shared.slots[shared.next_in_order]) {
        if (options.on_in_order) options.on_in_order(*shared.slots[shared.next_in_order]);
        ++shared.next_in_order;
      }
    }
  };

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(selected.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();

  BatchResult result;
  result.total = selected.size();
  for (auto& s : shared.slots)
    if (s) result.results.push_back(std::move(*s));
  result.interrupted = result.results.size() < selected.size();
  return result;
}

}  // namespace spinpdr::batch
