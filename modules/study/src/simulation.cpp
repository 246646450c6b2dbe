#include "spinpdr/study/simulation.h"

#include "spinpdr/core/track.h"
#include "spinpdr/io/rawlog_writer.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::study {

SimReport write_simulation(const sim::Scenario& sc, const std::string& prefix,
                           const SimOptions& options) {
  // The world first: a route that cannot be built fails before any file is opened.
  const sim::World world = sim::build_world(sc);
  SimReport report;
  report.files = sim::sim_files(prefix);
  io::RawlogWriter writer(report.files.rawlog, {true, options.gzip_level, options.sensor_label});
  core::Track truth;
  const auto walk = sim::simulate(sc, world, report.files, [&](const sim::SimSample& s) {
    writer.write(s.imu);
    truth.push_back({s.t_true_s, mrpt::poses::CPose2D(s.truth.x_m, s.truth.y_m, s.truth.phi_rad)});
  });
  report.samples = walk.samples;
  report.dropped = walk.dropped;
  report.meta = walk.meta;

  writer.commit();
  io::write_track(report.files.ground_truth, truth, walk.ground_truth_comment);
  io::write_steps(report.files.steps, walk.steps, walk.steps_comment);
  io::write_file_atomically(report.files.meta, report.meta.dump(2) + "\n");
  return report;
}

}  // namespace spinpdr::study
