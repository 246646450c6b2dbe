// pf_modes CONFIDENCE GROUND_TRUTH [--every N] [--within M]
//
// The particle filter's two heaviest modes on one run against the truth (issue 24): reads a
// run's track_<algo>_pf.confidence.txt and the walk's ground truth (spinpdr sim's _gt.txt),
// and prints every N-th step (default 10) the truth, each mode's weight and distance from it,
// and the filter's own converged flag. At the end: the steps flagged converged while the main
// mode was over M m off (default 5, the study's false convergence), and when a mode last lay
// within M m of the truth, with its rank and weight: on a run that ends far off, where the
// true hypothesis was lost. pf_study --keep DIR leaves the files: DIR/uniform/officeK/ and
// DIR/officeK_gt.txt.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"

namespace {

struct Row {
  long step = 0;
  double t_s = 0.0;
  double w[2] = {0.0, 0.0}, x[2] = {0.0, 0.0}, y[2] = {0.0, 0.0};
  bool converged = false;
};

std::vector<Row> read_confidence(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<Row> rows;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    const std::vector<std::string> tok{std::istream_iterator<std::string>(f), {}};
    if (tok.size() < 13)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": not a confidence row");
    Row r;
    r.t_s = std::stod(tok[0]);
    r.step = std::stol(tok[1]);
    for (int m = 0; m < 2; ++m) {
      r.w[m] = std::stod(tok[4 + 4 * m]);
      r.x[m] = std::stod(tok[5 + 4 * m]);
      r.y[m] = std::stod(tok[6 + 4 * m]);
    }
    r.converged = tok[12] == "1";
    rows.push_back(r);
  }
  return rows;
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 3 || (argc - 3) % 2 != 0) {
    std::cerr << "usage: pf_modes CONFIDENCE GROUND_TRUTH [--every N] [--within M]\n";
    return 2;
  }
  long every = 10;
  double within_m = 5.0;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--every")
      every = std::stol(argv[i + 1]);
    else if (a == "--within")
      within_m = std::stod(argv[i + 1]);
    else
      throw std::runtime_error("unknown option " + a);
  }
  const auto rows = read_confidence(argv[1]);
  const auto truth = spinpdr::io::read_track(argv[2]);
  std::cout
      << "| step | truth x y [m] | main weight | main off [m] | second weight | second off [m] "
         "| converged |\n|---|---|---|---|---|---|---|\n";
  long false_steps = 0, first_false = -1, last_seen = -1;
  int seen_rank = 0;
  double seen_w = 0.0, off_end = NAN;
  for (const auto& r : rows) {
    const auto p = spinpdr::eval::interpolate(truth, r.t_s);
    if (!p) continue;
    double off[2];
    for (int m = 0; m < 2; ++m) off[m] = std::hypot(r.x[m] - p->x(), r.y[m] - p->y());
    if (r.converged && off[0] > within_m) {
      ++false_steps;
      if (first_false < 0) first_false = r.step;
    }
    for (int m = 0; m < 2; ++m)
      if (off[m] <= within_m) last_seen = r.step, seen_rank = m + 1, seen_w = r.w[m];
    off_end = off[0];
    if (r.step % every == 0)
      std::cout << "| " << r.step << " | " << num(p->x(), 1) << " " << num(p->y(), 1) << " | "
                << num(r.w[0], 3) << " | " << num(off[0], 1) << " | " << num(r.w[1], 3) << " | "
                << num(off[1], 1) << " | " << (r.converged ? "yes" : "no") << " |\n";
  }
  std::cout << "\nsteps flagged converged while the main mode was over " << within_m
            << " m off: " << false_steps;
  if (first_false >= 0) std::cout << " (the first at step " << first_false << ")";
  std::cout << "\nmain mode's distance from the truth at the last step: " << num(off_end, 1)
            << " m; a mode last within " << within_m << " m of the truth: ";
  if (last_seen < 0)
    std::cout << "never\n";
  else
    std::cout << "step " << last_seen << ", the " << (seen_rank == 1 ? "main" : "second")
              << " mode, weight " << num(seen_w, 3) << "\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "pf_modes: " << e.what() << "\n";
  return 1;
}
