// step_counts [DATASETS_DIR]
//
// The paper's step detector (5 Hz low-pass of |a|, peaks above 11 m/s^2, 0.4 s apart) on the
// shared real recordings: the Oxford phone walks in six placements (true step counts) and the
// Xsens chest walks (28 steps each for k_calibration_test*), and the Oxford walks again with
// the adaptive detector; then, on the Xsens walks, how much of their disturbed magnetometer
// fused's gates let through (the field as the Xsens calibrated it: [spincal3d] fallback =
// factory, as config_ini/real/xsens_chest.ini). Prints Markdown tables.
#include <unistd.h>
#include <filesystem>

#include <iostream>

#include "spinpdr/study/study.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  const std::string data =
      argc > 1 ? argv[1] : std::string(SPINPDR_SOURCE_DIR) + "/../shared/datasets";
  if (!fs::is_directory(data)) {
    std::cerr << "step_counts: " << data << ": no such folder (the shared recordings)\n";
    return 1;
  }
  const auto work =
      fs::temp_directory_path() / ("spinpdr-step-counts-" + std::to_string(::getpid()));
  std::vector<spinpdr::study::RecordingRun> oxford, oxford_adaptive, xsens;
  for (const auto& f : spinpdr::study::files_in(data + "/oxford-steps", ".csv")) {
    oxford.push_back(spinpdr::study::import_and_run(spinpdr::io::ImportFormat::kOxford, f,
                                                    "[heading]\nalgorithms =\n",
                                                    (work / "oxford").string()));
    oxford_adaptive.push_back(spinpdr::study::import_and_run(
        spinpdr::io::ImportFormat::kOxford, f,
        "[heading]\nalgorithms =\n[step_detection]\nmethod = adaptive\n",
        (work / "oxford_adaptive").string()));
  }
  for (const auto& f : spinpdr::study::files_in(data + "/xsens-chest", ".txt"))
    xsens.push_back(spinpdr::study::import_and_run(
        spinpdr::io::ImportFormat::kXsens, f,
        "[sensor]\nup_axis = +x\nforward_axis = +z\n[spincal3d]\nfallback = factory\n"
        "[heading]\nalgorithms = fused\n",
        (work / "xsens").string()));
  std::cout << "Oxford step-counter walks (phone, six placements), paper detector:\n\n"
            << spinpdr::study::step_count_table(oxford)
            << "\nThe same walks with [step_detection] method = adaptive:\n\n"
            << spinpdr::study::step_count_table(oxford_adaptive)
            << "\nXsens chest walks (k_calibration_test*: 28 steps each; the others unknown):\n\n"
            << spinpdr::study::step_count_table(xsens)
            << "\nfused's gates on the Xsens walks (share of the magnetometer samples):\n\n"
            << spinpdr::study::fused_gate_table(xsens);
  fs::remove_all(work);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "step_counts: " << e.what() << "\n";
  return 1;
}
