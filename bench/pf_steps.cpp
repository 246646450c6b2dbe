// pf_steps TRACK TRUE_STEPS [--within S]
//
// The PDR's step lengths against the walker's (issue 24): reads a track the particle filter
// was given (track_<algo>.txt: t x y phi per step) and the simulated walk's true steps
// (spinpdr sim's _steps.txt: heel strike time and the path distance since the one before),
// pairs each PDR step with the true heel strike nearest in time (within S s, default 0.3),
// and prints, by the true step's length in 0.1 m bins, how many steps and the mean of PDR
// length over true length. A filter that learns one step scale for the walk learns a mix of
// these; the whole walk's ratio (PDR distance over true distance) is what pf_study calls the
// truth's. pf_study --keep DIR leaves the files: DIR/pose/officeK/track_spincal.txt and
// DIR/officeK_steps.txt.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "spinpdr/io/text_files.h"

namespace {

struct Bin {
  long count = 0;
  double ratio_sum = 0.0, pdr_m = 0.0, true_m = 0.0;
};

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 3 && argc != 5) {
    std::cerr << "usage: pf_steps TRACK TRUE_STEPS [--within S]\n";
    return 2;
  }
  double within_s = 0.3;
  if (argc == 5) {
    if (std::string(argv[3]) != "--within")
      throw std::runtime_error("unknown option " + std::string(argv[3]));
    within_s = std::stod(argv[4]);
  }
  const auto track = spinpdr::io::read_track(argv[1]);
  const auto truth = spinpdr::io::read_steps(argv[2]);
  if (truth.empty()) throw std::runtime_error(std::string(argv[2]) + ": no steps");
  std::map<long, Bin> bins;  // by the true length in 0.1 m
  Bin all;
  long unpaired = 0;
  for (std::size_t k = 1; k < track.size(); ++k) {
    const double t = track[k].t_s;
    const double len = std::hypot(track[k].pose.x() - track[k - 1].pose.x(),
                                  track[k].pose.y() - track[k - 1].pose.y());
    const auto it =
        std::lower_bound(truth.begin(), truth.end(), t,
                         [](const spinpdr::core::TrueStep& s, double t_s) { return s.t_s < t_s; });
    const spinpdr::core::TrueStep* best = nullptr;
    for (auto c : {it, it == truth.begin() ? it : it - 1})
      if (c != truth.end() && (!best || std::abs(c->t_s - t) < std::abs(best->t_s - t))) best = &*c;
    // A true step without its length (the file's second column is optional) pairs with none.
    if (!best || std::abs(best->t_s - t) > within_s || !(best->length_m.value_or(0.0) > 0.0)) {
      ++unpaired;
      continue;
    }
    const double true_m = *best->length_m;
    for (Bin* b : {&bins[std::lround(std::floor(true_m * 10.0))], &all}) {
      ++b->count;
      b->ratio_sum += len / true_m;
      b->pdr_m += len;
      b->true_m += true_m;
    }
  }
  std::printf("| true step m | steps | mean PDR / true | PDR m / true m |\n|---|---:|---:|---:|\n");
  for (const auto& [b, v] : bins)
    std::printf("| %.1f-%.1f | %ld | %.3f | %.3f |\n", 0.1 * b, 0.1 * (b + 1), v.count,
                v.ratio_sum / v.count, v.pdr_m / v.true_m);
  std::printf("| all | %ld | %.3f | %.3f |\n", all.count, all.ratio_sum / all.count,
              all.pdr_m / all.true_m);
  std::printf("\nPDR steps without a true heel strike within %.2f s: %ld\n", within_s, unpaired);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "pf_steps: " << e.what() << "\n";
  return 1;
}
