#include "spinpdr/batch/merge.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "spinpdr/core/errors.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

struct Source {
  std::string dir;
  Summary summary;
};

struct Placed {
  std::size_t order = 0;  ///< batch index (shards) or position in the inputs (unsharded)
  std::string from_dir;
  SummaryRun run;
};

// The merged runs in batch order, checked: one config, one kind of input, every shard once.
std::vector<Placed> place_runs(const std::vector<Source>& sources) {
  const auto& first = sources.front();
  const bool sharded = first.summary.shard.has_value();
  std::set<int> shards;
  for (const auto& s : sources) {
    const std::string where = s.dir + "/summary.json";
    if (s.summary.config != first.summary.config)
      throw core::IoError(where, "is from " + s.summary.config + ", " + first.dir +
                                     "/summary.json from " + first.summary.config +
                                     ": merge outputs of one batch INI");
    if (s.summary.shard.has_value() != sharded)
      throw core::IoError(where, "mixes sharded and unsharded outputs");
    if (!sharded) continue;
    if (s.summary.shard->count != first.summary.shard->count)
      throw core::IoError(where, "is shard " + s.summary.shard->text() + ", " + first.dir +
                                     " is shard " + first.summary.shard->text());
    if (!shards.insert(s.summary.shard->index).second)
      throw core::IoError(where, "shard " + s.summary.shard->text() + " is given twice");
  }
  if (sharded)
    for (int k = 0; k < first.summary.shard->count; ++k)
      if (!shards.count(k))
        throw core::IoError(first.dir, "shard " + std::to_string(k) + "/" +
                                           std::to_string(first.summary.shard->count) +
                                           " is missing from the merge");
  std::vector<Placed> placed;
  std::map<std::string, std::string> seen;  // run name -> input dir
  for (const auto& s : sources) {
    for (std::size_t i = 0; i < s.summary.runs.size(); ++i) {
      const auto& r = s.summary.runs[i];
      if (seen.count(r.name))
        throw core::IoError(s.dir + "/summary.json", "run '" + r.name + "' is also in " +
                                                         seen[r.name] + ": refusing to merge");
      seen[r.name] = s.dir;
      const std::size_t order = sharded ? static_cast<std::size_t>(s.summary.shard->index) +
                                              i * static_cast<std::size_t>(s.summary.shard->count)
                                        : placed.size();
      placed.push_back({order, s.dir, r});
    }
  }
  std::stable_sort(placed.begin(), placed.end(),
                   [](const Placed& a, const Placed& b) { return a.order < b.order; });
  return placed;
}

bool same_place(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// Copies (or moves) one run folder into place through a temporary name, so that `to` is
// either absent or complete.
void transfer(const fs::path& from, const fs::path& to, bool move) {
  std::error_code ec;
  if (move) {
    fs::rename(from, to, ec);
    if (!ec) return;  // else another file system: copy, then remove
  }
  const fs::path tmp =
      to.parent_path() / ("." + to.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp, ec);
  fs::copy(from, tmp, fs::copy_options::recursive, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    throw core::IoError(from.string(), "cannot be copied to " + to.string() + ": " + ec.message());
  }
  fs::rename(tmp, to, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    throw core::IoError(to.string(), "cannot be written: " + ec.message());
  }
  if (move) fs::remove_all(from, ec);
}

}  // namespace

Summary merge_outputs(const std::vector<std::string>& dirs, const std::string& out,
                      const MergeOptions& options) {
  if (dirs.empty()) throw core::IoError(out, "nothing to merge");
  std::vector<Source> sources;
  for (const auto& d : dirs) sources.push_back({d, read_summary(d)});
  const auto placed = place_runs(sources);

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw core::IoError(out, "cannot create the output folder: " + ec.message());
  for (const auto& p : placed) {
    const fs::path from = fs::path(p.from_dir) / p.run.dir;
    const fs::path to = fs::path(out) / p.run.dir;
    if (fs::exists(to, ec) && !same_place(from, to))
      throw core::IoError(to.string(),
                          "exists already: refusing to overwrite it with " + from.string());
  }
  Summary merged;
  merged.config = sources.front().summary.config;
  for (const auto& s : sources) {
    merged.runs_total += s.summary.runs_total;
    merged.runs_done += s.summary.runs_done;
    merged.runs_failed += s.summary.runs_failed;
    merged.runs_skipped += s.summary.runs_skipped;
    merged.interrupted = merged.interrupted || s.summary.interrupted;
  }
  for (const auto& p : placed) {
    const fs::path from = fs::path(p.from_dir) / p.run.dir;
    const fs::path to = fs::path(out) / p.run.dir;
    if (fs::exists(from, ec) && !same_place(from, to)) transfer(from, to, options.move);
    merged.runs.push_back(p.run);
  }
  write_summary(out, merged);
  return merged;
}

}  // namespace spinpdr::batch
