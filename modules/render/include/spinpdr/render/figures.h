#pragma once
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"
#include "spinpdr/render/image.h"
#include "spinpdr/render/options.h"
#include "spinpdr/render/palette.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace spinpdr::render {

/// One algorithm's track, drawn in the algorithm's style (algorithm_style) whichever others
/// are beside it, in drawing_order, and only when RenderOptions::draws it.
struct NamedTrack {
  std::string name;
  core::Track track;
};

/// Figure 1: every track on the floor plan (or on a metric grid), ground truth in black over
/// them, waypoints with the error vector of every track at the waypoint's time.
struct MapFigure {
  std::string title;
  std::vector<NamedTrack> tracks;
  std::optional<core::Track> ground_truth;
  std::vector<core::Waypoint> waypoints;
  const mrpt::maps::COccupancyGridMap2D* map = nullptr;  ///< nullptr: a metric grid
  /// The tracks drawn; empty: every track. With a focus the view is fitted to the ground truth,
  /// the waypoints and the waypoint_errors_for track (when there are), and a track that leaves
  /// it is cut at its edge, with a diamond where it leaves.
  std::vector<std::string> focus;
  /// The one track whose error at each waypoint is drawn ("": none); nullopt: every track's.
  std::optional<std::string> waypoint_errors_for;
};

/// World (x east, y north) [m] to pixel, as drawn: equal scale on both axes.
struct MapProjection {
  double x0_m = 0.0, y0_m = 0.0;  ///< world point at pixel (px0, py0)
  double px0 = 0.0, py0 = 0.0;
  double px_per_m = 1.0;
  double x_px(double x_m) const { return px0 + (x_m - x0_m) * px_per_m; }
  double y_px(double y_m) const { return py0 - (y_m - y0_m) * px_per_m; }
};
/// The projection render_map uses for this figure at this size.
MapProjection map_projection(const MapFigure& figure, const RenderOptions& options);
/// tracks_leaving_view, when given, gets how many drawn tracks leave the view (their diamonds),
/// so that a caption speaks of them only when there are some.
Image render_map(const MapFigure& figure, const RenderOptions& options,
                 std::size_t* tracks_leaving_view = nullptr);

/// A time series: t [s], values in the figure's unit.
struct Series {
  std::string name;
  std::vector<double> t_s;
  std::vector<double> values;
};

/// Figure 2 (the paper's Fig. 10): heading [rad, from east, CCW] against time of every
/// algorithm, drawn unwrapped (continuous through +-180 deg) in degrees on a y range from the
/// data. Each series starts within half a turn of the reference's heading at its first time
/// (the ground truth, else the series named `reference`, else the first drawn), so that two
/// headings 10 deg apart are drawn 10 deg apart.
struct HeadingFigure {
  std::string title;
  std::vector<Series> headings_rad;
  std::optional<Series> truth_rad;  ///< the ground truth's heading: black, drawn on top
  std::string reference;            ///< without truth: the series the others start near
  double t0_s = 0.0;                ///< the time axis counts from here
};
Image render_heading(const HeadingFigure& figure, const RenderOptions& options);

/// `heading` minus `reference` at heading's times, wrapped to (-pi, pi] [rad]; the reference
/// is interpolated the short way round, NaN outside its time span and across its gaps of more
/// than max_gap_s.
Series heading_error(const Series& heading_rad, const Series& reference_rad,
                     double max_gap_s = 1.0);

/// Figure 2b (the paper's Table 2 as a plot): each algorithm's heading minus the reference's
/// (the ground truth, or the run's reference algorithm), wrapped to (-180, 180] deg, against
/// time; the reference's own series, when among them, is left out.
struct HeadingErrorFigure {
  std::string title;
  std::vector<Series> headings_rad;
  Series reference_rad;
  std::string reference_label;  ///< what the errors are against, e.g. "ground truth"
  double t0_s = 0.0;            ///< the time axis counts from here
};
Image render_heading_error(const HeadingErrorFigure& figure, const RenderOptions& options);

/// Figure 3 (the paper's Fig. 8): low-passed |a| as the step detector sees it, the threshold
/// a peak must pass, and the detected peaks, between from_s and to_s (absolute).
struct StepSignalFigure {
  std::string title;
  std::vector<double> t_s, acc_lp_mps2, threshold_mps2;  ///< threshold: empty or one per t
  std::vector<double> peak_t_s, peak_mps2;
  double t0_s = 0.0;  ///< the time axis counts from here
  double from_s = -1e300, to_s = 1e300;
};
Image render_step_signal(const StepSignalFigure& figure, const RenderOptions& options);

/// Figure 4 (the paper's Fig. 9): the horizontal field of the spin before calibration with
/// the fitted ellipse (X - X0)^T A (X - X0) = 1, and after (soft_iron (X - X0)) with the
/// calibrated circle of radius_uT.
struct SpinFieldFigure {
  std::string title;
  std::vector<Eigen::Vector2d> raw_uT;  ///< (forward, left) body-frame components
  bool fitted = false;                  ///< false: only the raw points are drawn
  Eigen::Vector2d centre_uT = Eigen::Vector2d::Zero();
  Eigen::Matrix2d A_per_uT2 = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d soft_iron = Eigen::Matrix2d::Identity();
  double radius_uT = 0.0;
};
Image render_spin_field(const SpinFieldFigure& figure, const RenderOptions& options);

struct Particle {
  double x_m = 0.0, y_m = 0.0, phi_rad = 0.0, weight = 0.0;
};
struct ParticleSnapshot {
  double t_s = 0.0;
  std::vector<Particle> particles;
};
/// Figure 5: particle clouds at a few moments, each in its own colour, over the filtered
/// track (grey) and the floor plan.
struct ParticleFigure {
  std::string title;
  std::vector<ParticleSnapshot> snapshots;  ///< drawn as given; pick them before
  core::Track track;
  double t0_s = 0.0;  ///< the legend counts times from here
  const mrpt::maps::COccupancyGridMap2D* map = nullptr;
};
Image render_particles(const ParticleFigure& figure, const RenderOptions& options);

/// Up to n snapshots evenly spaced over `all` (the first and the last among them).
std::vector<ParticleSnapshot> pick_snapshots(const std::vector<ParticleSnapshot>& all,
                                             std::size_t n);

}  // namespace spinpdr::render
