// pf_deaths MAP PDR_TRACK GROUND_TRUTH START_X START_Y [--particles N] [--seed N]
//           [--set key=value]... [--length-factor F]
//
// Where and why the particle filter's particles die on one walk (issue 24, item 2): the map's
// cell classes (free, unknown, occupied, as MRPT stores them: P(free) above, at, below 0.5),
// the ground truth's clearance from blocked and from occupied cells, and the filter run on the
// PDR track (the same input the pipeline gives it) with a shadow copy of each step: the cloud
// before the step moved once more by the filter's model with its own random numbers, each
// killed particle's weight booked to the class of the first blocked cell its segment meets.
// Every tenth step and every re-seed: the truth, the estimate's error, spread, heading bias and
// scale, the share of weight killed and where, the truth's clearance; at the end the PDR steps
// longer than 1.5 m and, per re-seed, the steps since the last of them. --length-factor scales
// the PDR steps (an oracle's correction); PF_DEATHS_ALL=1 prints every step.
// The shadow is the same model, not the same draws: its shares are estimates of the filter's.
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "spinpdr/io/text_files.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"
#include "spinpdr/mapmatch/params.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace mm = spinpdr::mapmatch;

namespace {

enum CellClass { kFree = 0, kUnknown = 1, kOccupied = 2, kOutside = 3 };
const char* const kClassNames[] = {"free", "unknown", "occupied", "outside"};

struct Classes {
  const mrpt::maps::COccupancyGridMap2D* grid;
  const mm::OccupancyBitmap* map;
  CellClass of(int cx, int cy) const {
    if (cx < 0 || cy < 0 || cx >= map->width || cy >= map->height) return kOutside;
    if (!map->blocked_cell(cx, cy)) return kFree;
    // The PNG stores 0.5 as a grey level within 1/255 of it.
    const float p = grid->getCell(static_cast<unsigned>(cx), static_cast<unsigned>(cy));
    return std::abs(p - 0.5f) < 0.01f ? kUnknown : kOccupied;
  }
  // The class of the first blocked cell along the segment, sampled at a tenth of a cell.
  CellClass first_blocked(double x0, double y0, double x1, double y1) const {
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int n = 1 + static_cast<int>(10.0 * len / map->resolution_m);
    for (int k = 0; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      const int cx =
          static_cast<int>(std::floor((x0 + f * (x1 - x0) - map->x_min_m) / map->resolution_m));
      const int cy =
          static_cast<int>(std::floor((y0 + f * (y1 - y0) - map->y_min_m) / map->resolution_m));
      const CellClass c = of(cx, cy);
      if (c != kFree) return c;
    }
    return kUnknown;  // a corner touch the sampling missed: the rarer case, booked as unknown
  }
  // Distance from (x, y) to the nearest cell of class `want` (or any blocked one), up to r_m.
  double clearance(double x, double y, bool occupied_only, double r_m) const {
    const int r = static_cast<int>(r_m / map->resolution_m);
    const int cx = static_cast<int>((x - map->x_min_m) / map->resolution_m);
    const int cy = static_cast<int>((y - map->y_min_m) / map->resolution_m);
    double best = r_m;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const CellClass c = of(cx + dx, cy + dy);
        if (c == kFree || (occupied_only && c == kUnknown)) continue;
        best = std::min(best, std::hypot(dx, dy) * map->resolution_m);
      }
    return best;
  }
};

mrpt::poses::CPose2D truth_at(const spinpdr::core::Track& gt, double t) {
  std::size_t lo = 0, hi = gt.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (gt[mid].t_s <= t ? lo : hi) = mid;
  }
  return gt[lo].pose;
}

struct Args {
  mm::FilterParams params;
  std::string track, truth;
  double length_factor = 1.0;  // an oracle's correction of the PDR step lengths
};

Args parse(int argc, char** argv) {
  Args a;
  a.track = argv[2];
  a.truth = argv[3];
  std::string keys = "[particle_filter]\nenabled = true\nmap = " + std::string(argv[1]) +
                     "\nstart_x_m = " + argv[4] + "\nstart_y_m = " + argv[5] + "\n";
  for (int i = 6; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--particles")
      keys += "particles = " + v + "\n";
    else if (k == "--seed")
      keys += "seed = " + v + "\n";
    else if (k == "--length-factor")
      a.length_factor = std::atof(v.c_str());
    else if (k == "--set")
      keys += v.substr(0, v.find('=')) + " = " + v.substr(v.find('=') + 1) + "\n";
  }
  a.params = mm::FilterParams::load(spinpdr::config::Ini::parse(keys, "pf_deaths", "."));
  return a;
}

void print_classes(const mrpt::maps::COccupancyGridMap2D& grid, const Classes& cls) {
  std::size_t count[4] = {0, 0, 0, 0};
  std::map<float, std::size_t> near_half;  // the grey levels that stand for "unknown"
  for (int cy = 0; cy < cls.map->height; ++cy)
    for (int cx = 0; cx < cls.map->width; ++cx) {
      ++count[cls.of(cx, cy)];
      const float v = grid.getCell(static_cast<unsigned>(cx), static_cast<unsigned>(cy));
      if (std::abs(v - 0.5f) < 0.05f) ++near_half[v];
    }
  std::cout << "cell values within 0.05 of 0.5:";
  for (const auto& [v, n] : near_half)
    std::cout << ' ' << std::setprecision(6) << v << " (" << n << ")";
  std::cout << "\nmap cells: free " << count[0] << ", unknown " << count[1] << ", occupied "
            << count[2] << " (" << cls.map->resolution_m << " m)\n";
}

// The weight share of the cloud before this step that the step kills, by cell class.
struct Deaths {
  double by_class[4] = {0, 0, 0, 0};
  double total() const { return by_class[0] + by_class[1] + by_class[2] + by_class[3]; }
};

Deaths shadow_step(const mm::ParticleFilter& pf, const mm::FilterParams& p, const Classes& cls,
                   double len, double psi, double prev_psi, std::mt19937_64& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  const auto snap = pf.snapshot();
  const double scale = pf.estimates().back().scale;
  const bool unknown_length = p.max_step_m > 0.0 && len > p.max_step_m;
  Deaths d;
  double wsum = 0.0;
  for (std::size_t i = 0; i < snap.x_m.size(); ++i) {
    const double bias = std::remainder(snap.phi_rad[i] - prev_psi, 2.0 * M_PI);
    const double dir = psi + bias + p.heading_sigma_deg * M_PI / 180.0 * nd(rng);
    const double l =
        unknown_length ? p.max_step_m * ud(rng) : len * scale * (1.0 + p.length_sigma * nd(rng));
    const double x1 = snap.x_m[i] + l * std::cos(dir), y1 = snap.y_m[i] + l * std::sin(dir);
    wsum += snap.weight[i];
    if (mm::segment_blocked(*cls.map, snap.x_m[i], snap.y_m[i], x1, y1))
      d.by_class[cls.first_blocked(snap.x_m[i], snap.y_m[i], x1, y1)] += snap.weight[i];
  }
  for (double& v : d.by_class) v /= wsum;
  return d;
}

// One line of the per-step table (the header in main).
void print_step(std::size_t k, const mrpt::poses::CPose2D& truth, const mm::Estimate& e,
                const Deaths& d, double clear_blocked_m, double clear_occupied_m, bool reseeded) {
  std::cout << k << ' ' << truth.x() << ' ' << truth.y() << ' '
            << std::hypot(e.x_m - truth.x(), e.y_m - truth.y()) << ' ' << e.spread_m << ' '
            << d.total() << ' ' << d.by_class[kUnknown] << ' ' << d.by_class[kOccupied] << ' '
            << clear_blocked_m << ' ' << clear_occupied_m << ' ' << e.bias_rad * 180.0 / M_PI << ' '
            << std::setprecision(3) << e.scale << std::setprecision(2)
            << (reseeded ? " RESEED" : "") << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: pf_deaths MAP PDR_TRACK GROUND_TRUTH START_X START_Y [--particles N] "
                 "[--seed N] [--set key=value]... [--length-factor F]\n";
    return 2;
  }
  const Args a = parse(argc, argv);
  const auto& p = a.params;
  const auto grid = mm::load_map(p.map);
  const auto map = mm::make_bitmap(grid, p.free_threshold);
  const Classes cls{&grid, &map};
  print_classes(grid, cls);
  const auto track = spinpdr::io::read_track(a.track);
  const auto gt = spinpdr::io::read_track(a.truth);
  mm::ParticleFilter pf(p, map);
  pf.reset_at(track.front().t_s, p.start_x_m, p.start_y_m, track.front().pose.phi());
  std::mt19937_64 rng(12345);
  Deaths died;
  double clear_sum = 0.0, clear_occ_sum = 0.0, clear_lt1 = 0, clear_occ_lt1 = 0;
  std::vector<std::pair<std::size_t, double>> long_steps;
  std::string reseed_gaps;
  std::cout << "# step truth_x truth_y err_m spread_m dead_share dead_unknown dead_occupied "
               "truth_clear_blocked_m truth_clear_occupied_m bias_deg scale\n"
            << std::fixed << std::setprecision(2);
  for (std::size_t k = 1; k < track.size(); ++k) {
    const double len = a.length_factor * std::hypot(track[k].pose.x() - track[k - 1].pose.x(),
                                                    track[k].pose.y() - track[k - 1].pose.y());
    if (len > 1.5) long_steps.emplace_back(k, len);
    const double psi = track[k].pose.phi();
    const Deaths d = shadow_step(pf, p, cls, len, psi, track[k - 1].pose.phi(), rng);
    const std::size_t reseeds_before = pf.reseeds().size();
    pf.step({track[k].t_s, len, psi, std::nullopt});
    const auto truth = truth_at(gt, track[k].t_s);
    const auto& e = pf.estimates().back();
    const double cb = cls.clearance(truth.x(), truth.y(), false, 3.0);
    const double co = cls.clearance(truth.x(), truth.y(), true, 3.0);
    clear_sum += cb;
    clear_occ_sum += co;
    clear_lt1 += cb < 1.0;
    clear_occ_lt1 += co < 1.0;
    for (int c = 0; c < 4; ++c) died.by_class[c] += d.by_class[c];
    const bool reseeded = pf.reseeds().size() > reseeds_before;
    if (reseeded)
      reseed_gaps += " " + std::to_string(k) + " (" +
                     (long_steps.empty() ? "-" : std::to_string(k - long_steps.back().first)) + ")";
    if (k % 10 == 0 || reseeded || std::getenv("PF_DEATHS_ALL"))
      print_step(k, truth, e, d, cb, co, reseeded);
  }
  const double steps = static_cast<double>(track.size() - 1), all = died.total();
  std::cout << "particle weight killed per step (shadow): " << std::setprecision(4) << all / steps
            << "; of it at unknown cells " << died.by_class[kUnknown] / all << ", occupied "
            << died.by_class[kOccupied] / all << ", outside " << died.by_class[kOutside] / all
            << "\ntruth clearance (<= 3 m): from any blocked cell mean " << clear_sum / steps
            << " m, under 1 m on " << clear_lt1 / steps << " of steps; from occupied cells mean "
            << clear_occ_sum / steps << " m, under 1 m on " << clear_occ_lt1 / steps
            << "\nPDR steps over 1.5 m (step: length):" << std::setprecision(2);
  for (const auto& [k, l] : long_steps) std::cout << ' ' << k << ": " << l;
  std::cout << "\nreseeds: " << pf.reseeds().size()
            << ", at step (steps since the last PDR step over 1.5 m):" << reseed_gaps << "\n";
  return 0;
}
