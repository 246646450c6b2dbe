#include "report_fixture.h"

#include <filesystem>
#include <fstream>

#include "spinpdr/config/ini.h"
#include "spinpdr/pipeline/run.h"

namespace spinpdr::test {

const ReportBatch& ReportBatch::get() {
  static const ReportBatch batch;
  return batch;
}

ReportBatch::ReportBatch() {
  auto cfg = pipeline::RunConfig::load(
      config::Ini::load(std::string(SPINPDR_SOURCE_DIR) + "/config_ini/paper_chest.ini"));
  for (const char* name : {"loop_a", "loop_b"}) {
    cfg.name = name;
    pipeline::run(cfg, out());
  }
  write_bytes(dir_.file("out/summary.json"), summary_json());
}

std::string ReportBatch::copy_to(const TempDir& dir) const {
  const std::string to = dir.file("out");
  std::filesystem::copy(out(), to, std::filesystem::copy_options::recursive);
  return to;
}

nlohmann::ordered_json ReportBatch::metrics(const std::string& run) const {
  return nlohmann::ordered_json::parse(read_bytes(out() + "/" + run + "/metrics.json"));
}

std::string summary_json() {
  return R"({"batch": {"config": "batch.ini", "runs_total": 3, "runs_done": 3, "runs_failed": 1,
 "interrupted": false, "shard": null},
 "runs": [{"name": "loop_a", "status": "ok", "error": null, "dir": "loop_a"},
          {"name": "broken", "status": "error",
           "error": "/data/broken.rawlog: not an MRPT rawlog <truncated>", "dir": "broken"},
          {"name": "loop_b", "status": "ok", "error": null, "dir": "loop_b"}]})";
}

}  // namespace spinpdr::test
