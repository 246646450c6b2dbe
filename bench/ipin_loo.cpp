// ipin_loo [DATASETS_DIR]
//
// The six shared IPIN 2023 trials with the step length fitted on the other five (leave one
// out): per algorithm the median closure %, waypoint 75th-percentile error and the same after
// SE(2) alignment, the constants used for each trial, and each trial's figures. Issue goals for the
// best algorithm: 3 %, 3.5 m, 2 m.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "spinpdr/study/loo.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  const std::string data =
      argc > 1 ? argv[1] : std::string(SPINPDR_SOURCE_DIR) + "/../shared/datasets";
  const auto trials = spinpdr::study::files_in(data + "/ipin2023-t3", ".txt");
  if (trials.empty()) {
    std::cerr << "ipin_loo: no IPIN trials in " << data << "/ipin2023-t3\n";
    return 1;
  }
  const auto work = fs::temp_directory_path() / ("spinpdr-ipin-loo-" + std::to_string(::getpid()));
  const auto loo = spinpdr::study::ipin_leave_one_out(
      trials,
      spinpdr::study::shared_run_sections(std::string(SPINPDR_SOURCE_DIR) +
                                          "/config_ini/real/ipin2023.ini"),
      work.string());
  std::cout << "IPIN 2023 Track 3 training trials, k fitted on the other trials:\n\n"
            << spinpdr::study::leave_one_out_table(loo) << "\n"
            << spinpdr::study::leave_one_out_per_run(loo);
  fs::remove_all(work);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "ipin_loo: " << e.what() << "\n";
  return 1;
}
