// pdr_basic [HEADING_DEG]: dead-reckons a synthetic walk with spinpdr's estimators and prints
// its track, one pose a line, `t x y phi` (spinpdr's track file format).
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/dead_reckoning.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pdr/step_length.h"

namespace core = spinpdr::core;
namespace pdr = spinpdr::pdr;

int main(int argc, char** argv) {
  // Taken from the command line so that a test can check the track against a heading of its
  // own choosing [deg, CCW from east].
  const double psi_rad = (argc > 1 ? std::atof(argv[1]) : 30.0) * core::kDegToRad;
  const double rate_hz = 100.0, standing_s = 2.0, walking_s = 5.0, step_hz = 1.8;
  const double g_mps2 = 9.81, bounce_mps2 = 3.5, field_uT = 20.0, dip_uT = 40.0;

  pdr::StepDetector detector(pdr::StepDetectionParams{}, rate_hz);
  // The synthetic field has no hard or soft iron for a spin calibration to remove.
  pdr::MagneticHeading heading(pdr::HorizontalCalibration{}, 0.0);
  pdr::StepLengthParams length;
  // k belongs to a sensor and its placement (`spinpdr fit-steps` fits it); the paper's 0.052
  // would make this bounce a 0.34 m step.
  length.k = 0.1;
  pdr::DeadReckoning track;

  const auto print = [](const auto& p) {
    std::cout << p.t_s << ' ' << p.pose.x() << ' ' << p.pose.y() << ' ' << p.pose.phi() << '\n';
  };
  const int samples = static_cast<int>((standing_s + walking_s) * rate_hz);
  for (int i = 0; i < samples; ++i) {
    pdr::BodySample s;
    s.t_s = i / rate_hz;
    // Walking bounces |a| around g once a step; peaks above 11 m/s^2 are what the paper's
    // detector counts, so standing (|a| = g) makes no steps.
    const double walk_s = s.t_s - standing_s;
    const double bounce =
        walk_s > 0.0 ? bounce_mps2 * std::sin(2.0 * M_PI * step_hz * walk_s) : 0.0;
    s.acc_mps2 = {0.0, 0.0, g_mps2 + bounce};
    // A level sensor facing psi sees the northward field as (H sin psi, H cos psi) on its
    // forward and left axes (heading.h); the dip points the rest of it down.
    s.mag_uT = {field_uT * std::sin(psi_rad), field_uT * std::cos(psi_rad), -dip_uT};
    s.has_acc = s.has_mag = true;

    heading.update(s);
    const auto step = detector.update(s.t_s, s.acc_mps2.norm());
    const auto psi = heading.heading_rad();
    if (!psi) continue;
    // A real run starts the track at the start of walking; here nothing moves the walker
    // before the first step, so the first sample will do.
    if (!track.started()) print(track.start(s.t_s, *psi));
    track.add_heading(*psi);
    if (step) print(track.step(step->t_s, pdr::step_length_m(length, *step)));
  }
  return EXIT_SUCCESS;
}
