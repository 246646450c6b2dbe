// ipin_closure [DATASETS_DIR]
//
// Every heading algorithm on the six IPIN 2023 Track 3 training trials (closed loops, phone
// held in front of the body): imports each logfile, runs it with the settings of
// config_ini/real/ipin2023.ini (study::shared_run_sections) and prints closure % per trial and
// algorithm as a Markdown table, with how many trials the methods beyond the paper win (spincal3d,
// fused, smoothed, gridded, live), how many spincal3d or fused win among the eight of issue 5
// (smoothed, gridded and live left out), and how many live wins among the causal methods
// (smoothed and gridded left out).
#include <unistd.h>
#include <filesystem>

#include <iostream>

#include "spinpdr/study/study.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  const std::string data =
      argc > 1 ? argv[1] : std::string(SPINPDR_SOURCE_DIR) + "/../shared/datasets";
  if (!fs::is_directory(data + "/ipin2023-t3")) {
    std::cerr << "ipin_closure: " << data << "/ipin2023-t3: no such folder (the shared trials)\n";
    return 1;
  }
  const auto work =
      fs::temp_directory_path() / ("spinpdr-ipin-closure-" + std::to_string(::getpid()));
  std::vector<spinpdr::study::RecordingRun> runs;
  for (const auto& f : spinpdr::study::files_in(data + "/ipin2023-t3", ".txt"))
    runs.push_back(spinpdr::study::import_and_run(
        spinpdr::io::ImportFormat::kIpin, f,
        spinpdr::study::shared_run_sections(std::string(SPINPDR_SOURCE_DIR) +
                                            "/config_ini/real/ipin2023.ini"),
        work.string()));
  const auto table = spinpdr::study::closure_table(runs);
  std::cout << "IPIN 2023 Track 3 training trials: closure % of the distance walked\n\n"
            << spinpdr::study::to_markdown(table)
            << "\nspincal3d, fused, smoothed, gridded or live best on "
            << table.best_count({"spincal3d", "fused", "smoothed", "gridded", "live"}) << " of "
            << table.runs.size()
            << " trials; without smoothed, gridded and live, spincal3d or fused best on "
            << spinpdr::study::closure_table(runs, {"smoothed", "gridded", "live"})
                   .best_count({"spincal3d", "fused"})
            << "; among the causal methods (without smoothed and gridded), live best on "
            << spinpdr::study::closure_table(runs, {"smoothed", "gridded"}).best_count({"live"})
            << "\n";
  fs::remove_all(work);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "ipin_closure: " << e.what() << "\n";
  return 1;
}
