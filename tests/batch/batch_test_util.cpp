#include "batch_test_util.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "spinpdr/config/ini.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/sim/simulate.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::batch::test {

namespace fs = std::filesystem;

std::string short_walk(const std::string& dir, const std::string& name, unsigned seed) {
  const std::string prefix = (fs::path(dir) / name).string();
  const auto files = sim::sim_files(prefix);
  if (fs::exists(files.rawlog)) return files.rawlog;
  auto ini = config::Ini::load(std::string(SPINPDR_SOURCE_DIR) +
                               "/config_ini/scenarios/paper_loop150.ini");
  ini.set("route", "length_m", "20", "test");
  ini.set("spin", "turns", "2", "test");
  auto scenario = sim::load_scenario(ini);
  scenario.seed = seed;
  study::write_simulation(scenario, prefix, {1, "IMU"});
  return files.rawlog;
}

std::vector<std::pair<std::string, std::string>> tree(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files.emplace_back(fs::relative(e.path(), dir).string(),
                         spinpdr::test::read_bytes(e.path().string()));
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> temp_files(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      found.push_back(e.path().string());
  return found;
}

}  // namespace spinpdr::batch::test
