#pragma once
#include <string>
#include <vector>

#include "spinpdr/batch/summary.h"

namespace spinpdr::batch {

struct MergeOptions {
  bool move = false;  ///< move the run folders instead of copying them
};

/// Merges the outputs of `spinpdr run` (OUT folders with summary.json) into `out`: every run
/// folder is copied (or moved) to `out`/<dir>, each through a temporary name, and one
/// summary.json and summary.csv are written for all. The inputs must come from one batch INI
/// and be either all the shards K/N of one N (the merged runs are put back in batch order,
/// run i of shard K being batch run K + i N) or all unsharded (runs in the order given).
/// Refuses (core::IoError, before anything is copied) duplicate run names, missing or repeated
/// shards, and a run folder that already exists in `out` (other than the input's own).
Summary merge_outputs(const std::vector<std::string>& dirs, const std::string& out,
                      const MergeOptions& options = {});

}  // namespace spinpdr::batch
