#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.h"
#include "spinpdr/batch/batch_run.h"
#include "spinpdr/batch/summary.h"

namespace spinpdr::app {
namespace {

struct RunArgs {
  std::string config;
  std::string out = "out";
  std::vector<std::string> sets;
  int jobs = 0;  ///< 0: all cores
  std::string shard;
  bool dry_run = false;
  bool quiet = false;
};

// Set by SIGINT or SIGTERM; the batch starts no new run once it is set. The handler is reset
// on its first call (SA_RESETHAND), so that a second Ctrl-C stops the process at once.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) {
  g_stop.store(true);
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string cell(const std::optional<double>& v, int precision) {
  if (!v) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << *v;
  return o.str();
}

void print_summary(const batch::RunResult& r) {
  const auto& m = r.metrics;
  std::cout << "run " << m.run << ": " << m.samples << " samples, " << m.steps.detected << " steps";
  if (m.steps.true_steps) std::cout << " (true " << *m.steps.true_steps << ")";
  std::cout << "; outputs in " << r.out_dir << "\n";
  // A closure of an open walk is only how far it went: the cells say so rather than show it.
  if (!m.closed) std::cout << "  closure: n/a (not a loop: " << m.closed_why << ")\n";
  const auto closure = [&](const std::optional<double>& v) {
    return m.closed ? cell(v, 2) : std::string("n/a");
  };
  std::cout << "  " << std::left << std::setw(12) << "algorithm" << std::right << std::setw(12)
            << "distance_m" << std::setw(11) << "dist_err_%" << std::setw(11) << "closure_m"
            << std::setw(11) << "closure_%" << std::setw(9) << "ate_m" << std::setw(10) << "final_m"
            << "  status\n";
  for (const auto& [name, a] : m.algorithms) {
    std::cout << "  " << std::left << std::setw(12) << name << std::right << std::setw(12)
              << cell(a.distance_m, 2) << std::setw(11) << cell(a.distance_error_pct, 1)
              << std::setw(11) << closure(a.closure_error_m) << std::setw(11)
              << closure(a.closure_pct) << std::setw(9) << cell(a.ate_rmse_m, 2) << std::setw(10)
              << cell(a.final_error_m, 2) << "  " << (a.ok ? "ok" : "error") << "\n";
  }
  std::cout << std::flush;
}

std::string clock_text(double s) {
  const long t = std::lround(s);
  std::ostringstream o;
  o << t / 60 << ':' << std::setw(2) << std::setfill('0') << t % 60;
  return o.str();
}

// Progress on stderr: one line redrawn in place on a terminal, a log line per run otherwise.
class Reporter {
 public:
  explicit Reporter(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}

  void finished(const batch::RunResult& r, const batch::Progress& p) {
    if (quiet_) return;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.samples) / p.elapsed_s : 0.0;
    const double eta = p.done > 0 ? p.elapsed_s / static_cast<double>(p.done) *
                                        static_cast<double>(p.total - p.done)
                                  : 0.0;
    std::ostringstream o;
    o << "[" << p.done << "/" << p.total << "] ";
    if (tty_) {
      o << std::fixed << std::setprecision(0) << rate << " samples/s, ETA " << clock_text(eta);
      if (p.failed) o << ", " << p.failed << " failed";
      if (p.skipped) o << ", " << p.skipped << " skipped";
      if (p.stopping) o << ", interrupted: finishing the runs under way";
      std::cerr << "\r\033[K" << o.str() << std::flush;
      drawn_ = true;
    } else {
      o << r.name << ' '
        << (r.ok        ? "ok"
            : r.skipped ? "skipped"
                        : "error")
        << " (" << std::fixed << std::setprecision(1) << r.seconds << " s)";
      std::cerr << "spinpdr run: " << o.str() << "\n";
    }
  }

  void start(std::size_t total) {
    if (quiet_ || !tty_) return;
    std::cerr << "[0/" << total << "] started" << std::flush;
    drawn_ = true;
  }

  // Before any other output, so that it does not land on the progress line.
  void clear() {
    if (drawn_) std::cerr << "\r\033[K" << std::flush;
    drawn_ = false;
  }

 private:
  bool quiet_, tty_;
  bool drawn_ = false;
};

int dry_run(const batch::BatchSpec& spec, const RunArgs& args,
            const std::optional<batch::Shard>& shard) {
  for (const auto i : batch::shard_indices(spec.runs.size(), shard)) {
    const auto& run = spec.runs[i];
    const auto& cfg = run.config;
    std::cout << "[run " << i << ": " << run.name << "] -> " << args.out << "/" << run.name
              << "\n; rawlog: " << cfg.input.rawlog << (cfg.input.source.empty() ? "" : " (from ")
              << cfg.input.source << (cfg.input.source.empty() ? "" : ")") << "\n"
              << batch::describe_run(run)
              << "; every other key: its default (spinpdr keys --section SECTION lists them)\n\n";
  }
  return 0;
}

int run_command(const RunArgs& args) {
  try {
    std::vector<batch::SetOverride> sets;
    for (const auto& s : args.sets) sets.push_back(batch::parse_set(s));
    const auto spec = batch::load_batch(args.config, sets);
    std::optional<batch::Shard> shard;
    if (!args.shard.empty()) shard = batch::parse_shard(args.shard);
    if (args.dry_run) return dry_run(spec, args, shard);

    install_signal_handlers();
    Reporter reporter(args.quiet);
    batch::BatchOptions options;
    options.jobs = args.jobs > 0
                       ? args.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    options.shard = shard;
    options.stop = &g_stop;
    options.on_finished = [&](const batch::RunResult& r, const batch::Progress& p) {
      reporter.finished(r, p);
    };
    options.on_in_order = [&](const batch::RunResult& r) {
      reporter.clear();
      for (const auto& w : r.warnings) std::cerr << "spinpdr run: warning: " << w << "\n";
      if (r.skipped) std::cerr << "spinpdr run: skipped: run " << r.name << ": " << r.error << "\n";
      if (!r.ok && !r.skipped)
        std::cerr << "spinpdr run: error: run " << r.name << ": " << r.error << "\n";
      if (r.ok && !args.quiet) print_summary(r);
    };
    std::vector<std::string> names;
    for (const auto& r : spec.runs) names.push_back(r.name);
    const auto earlier =
        batch::earlier_runs_warning(args.out, batch::earlier_run_folders(args.out, names));
    if (!earlier.empty()) std::cerr << "spinpdr run: warning: " << earlier << "\n";
    reporter.start(batch::shard_indices(spec.runs.size(), shard).size());
    const auto result = batch::run_batch(spec, args.out, options);
    reporter.clear();
    const auto summary = batch::make_summary(args.config, result, shard);
    batch::write_summary(args.out, summary);
    for (const auto& w : batch::finish_batch(args.out, spec.runs.front().render))
      std::cerr << "spinpdr run: warning: " << w << "\n";
    if (!args.quiet || result.interrupted || summary.runs_failed > 0)
      std::cerr << "spinpdr run: " << summary.runs_done << " of " << summary.runs_total
                << " runs done, " << summary.runs_failed << " failed"
                << (summary.runs_skipped ? ", " + std::to_string(summary.runs_skipped) + " skipped"
                                         : std::string())
                << (result.interrupted ? ", interrupted" : "") << "; summary in " << args.out
                << "/summary.csv\n";
    if (result.interrupted) return 130;
    return summary.runs_failed > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr run: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run", "Dead-reckon one walk or a batch of walks with every configured heading method");
  cmd->add_option("config", args->config, "Run or batch INI file (see config_ini/demo.ini)")
      ->required();
  cmd->add_option("--out", args->out, "Output folder; each run writes OUT/<run name>/")
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "section.key=value: override a key in every run (repeatable)");
  cmd->add_option("-j,--jobs", args->jobs, "Runs at a time (threads); default: all cores")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", args->shard,
                  "K/N: only the runs whose index in the batch modulo N is K (0 <= K < N)")
      ->check([](const std::string& s) {
        try {
          batch::parse_shard(s);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      });
  cmd->add_flag("--dry-run", args->dry_run,
                "Print every run's resolved configuration (key = value ; where from), run nothing");
  cmd->add_flag("--quiet", args->quiet, "Print warnings and errors only, no progress");
  cmd->footer(
      "A batch INI holds the sections of a run INI, which apply to every run, and a [batch]\n"
      "section: 'runs = a, b' names runs defined by [run.a], [run.b] sections, or\n"
      "'rawlogs = GLOB' (relative to the INI) makes one run per matching file, named after it.\n"
      "In [run.NAME], every key is section.key = value (e.g. input.rawlog = walk.rawlog,\n"
      "step_length.k = 0.1). Precedence: defaults < global sections < [run.NAME] < --set.\n"
      "An INI without [batch] is a batch of one run.\n\n"
      "Writes per run OUT/<run>/: track_<algo>.txt (t x y phi per step) and .tum,\n"
      "heading_<algo>.txt (t psi, 10 rows/s; [output] sample_rate_hz = 0 for every IMU\n"
      "sample), steps.csv and metrics.json; and for the\n"
      "batch OUT/summary.csv (a row per run and algorithm), OUT/summary.json and the report:\n"
      "OUT/<run>/fig_*.png, OUT/report.md and a self-contained OUT/report.html ([render]\n"
      "sets the figures' size and which are drawn). An algorithm\n"
      "that cannot run on a recording (no spin found, no magnetometer) has status \"error\" and\n"
      "its run still succeeds; a run whose input cannot be read is recorded as failed and the\n"
      "others go on; with '[batch] skip_missing = true' a run whose input file does not exist\n"
      "is skipped (status \"skipped\", one line on stderr) and is not a failure. Outputs do\n"
      "not depend on --jobs. Ctrl-C (or SIGTERM) starts no new run,\n"
      "lets the runs under way finish and writes a summary marked \"interrupted\"; a second\n"
      "Ctrl-C stops at once. Merge the outputs of --shard runs with 'spinpdr merge'.\n"
      "Exit status: 0; 1 when the INI cannot be used or a run failed; 130 when interrupted.");
  return [args] { return run_command(*args); };
}

}  // namespace spinpdr::app
