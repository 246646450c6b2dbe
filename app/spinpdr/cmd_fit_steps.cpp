#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "spinpdr/batch/batch_config.h"
#include "spinpdr/pipeline/step_fit.h"

namespace spinpdr::app {
namespace {

struct FitArgs {
  std::vector<std::string> configs;
  std::string out = "out/fit-steps";
};

void print_row(const pipeline::StepFit& f) {
  std::cout << "  " << std::left << std::setw(36) << f.run << std::right << std::setw(7) << f.steps
            << std::setw(10) << f.steps_off_path << std::setw(12) << std::fixed
            << std::setprecision(2) << f.distance_m << "  " << std::left << std::setw(13)
            << f.distance_source << std::right << std::setw(9) << std::setprecision(4) << f.k
            << std::setw(13) << f.weinberg_k << "\n";
}

// Runs every run of one run or batch INI, steps only, and adds the fits of those with a known
// walked distance to `fits`. Returns the number of runs that failed.
int fit_config(const std::string& path, const std::string& out,
               std::vector<pipeline::StepFit>& fits) {
  // Steps only: every other section (step detection, sensor axes, walk start) applies.
  const auto spec = batch::load_batch(path, {batch::parse_set("heading.algorithms=")});
  int failures = 0;
  for (const auto& run : spec.runs) {
    try {
      const auto& cfg = run.config;
      if (spec.skip_missing) {
        const auto missing = batch::missing_input(cfg);
        if (!missing.empty()) {
          std::cerr << "spinpdr fit-steps: skipped: run " << run.name << ": " << missing << "\n";
          continue;
        }
      }
      const auto outcome = pipeline::run(cfg, out);
      std::string why;
      if (auto f = pipeline::fit_step_length(outcome, why)) {
        fits.push_back(*f);
      } else {
        std::cerr << "spinpdr fit-steps: skipped: " << why << "\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "spinpdr fit-steps: error: run " << run.name << ": " << e.what() << "\n";
      ++failures;
    }
  }
  return failures;
}

int fit_command(const FitArgs& args) {
  std::vector<pipeline::StepFit> fits;
  int failures = 0;
  for (const auto& path : args.configs) {
    try {
      failures += fit_config(path, args.out, fits);
    } catch (const std::exception& e) {
      std::cerr << "spinpdr fit-steps: error: " << e.what() << "\n";
      ++failures;
    }
  }
  if (fits.empty()) {
    std::cerr << "spinpdr fit-steps: no run with a known walked distance\n";
    return 1;
  }
  std::cout << "  " << std::left << std::setw(36) << "run" << std::right << std::setw(7) << "steps"
            << std::setw(10) << "off_path" << std::setw(12) << "distance_m"
            << "  " << std::left << std::setw(13) << "from" << std::right << std::setw(9) << "k"
            << std::setw(13) << "weinberg_k"
            << "\n";
  for (const auto& f : fits) print_row(f);
  const auto pooled = pipeline::pool(fits);
  if (fits.size() > 1) print_row(pooled);
  std::cout << "\nINI lines (pooled over " << fits.size() << " run" << (fits.size() > 1 ? "s" : "")
            << "):\n[step_length]\nmodel = linear\nk = " << std::setprecision(4) << pooled.k
            << "\n; or: model = weinberg\n; weinberg_k = " << pooled.weinberg_k << "\n";
  return failures > 0 ? 1 : 0;
}

}  // namespace

Action add_fit_steps_command(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  auto* cmd =
      app.add_subcommand("fit-steps", "Fit the step-length constants on walks of known length");
  cmd->add_option("configs", args->configs,
                  "Run or batch INI files whose walks have ground truth or waypoints")
      ->required();
  cmd->add_option("--out", args->out, "Folder for the steps-only runs")->capture_default_str();
  cmd->footer(
      "Runs the steps only (its [step_detection] applies) of each run INI, or of every run of\n"
      "a batch INI ([batch] skip_missing = true skips runs whose input is missing), and fits\n"
      "the linear model's k and Weinberg's constant so that the steps add up to the distance\n"
      "walked: the length of the ground-truth track from the start of walking, or of the\n"
      "polyline through the waypoints (a lower bound, so k comes out low where the walk\n"
      "between waypoints is not straight). Against waypoints only the steps between two\n"
      "successive waypoints at different places are fitted: those before the first, after\n"
      "the last or at a stand (the same point twice) are detected but not walked, and are\n"
      "counted as off_path. Prints the fit per run and pooled over all runs, and the INI\n"
      "lines to use.");
  return [args] { return fit_command(*args); };
}

}  // namespace spinpdr::app
