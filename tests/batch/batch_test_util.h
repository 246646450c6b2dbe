#pragma once
// Shared helpers of the batch tests: short simulated walks and batch INIs in a temp folder.
#include <string>
#include <vector>

namespace spinpdr::batch::test {

/// A short simulated walk (the paper's scenario cut to a 20 m loop and two turns in place,
/// about 25 s at 100 Hz) written to `dir`/<name>.rawlog with its ground truth and true steps,
/// cached per (dir, name, seed) within the process. Returns the rawlog's path.
std::string short_walk(const std::string& dir, const std::string& name, unsigned seed);

/// Every regular file under `dir` (relative path -> bytes), for comparing two outputs.
std::vector<std::pair<std::string, std::string>> tree(const std::string& dir);

/// The files under `dir` whose name holds ".tmp-" (left-overs of an interrupted write).
std::vector<std::string> temp_files(const std::string& dir);

}  // namespace spinpdr::batch::test
