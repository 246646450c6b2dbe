// The barometer floor detector (spinpdr/pdr/floor_detector.h) on synthetic pressure: storeys,
// weather drift and sensor noise, with fixed seeds.
#include "spinpdr/pdr/floor_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {
namespace {

constexpr double kRate_hz = 10.0;  // the shared IPIN phones' barometers
constexpr double kP0_hpa = 980.0;

// A walk's altitude: flat, then legs that each climb `rise_m` at `climb_mps` and stand for
// `stay_s` after.
struct Leg {
  double rise_m, stay_s;
};

struct Walk {
  double start_s = 60.0;
  double climb_mps = 0.25;  // stairs: a 3 m storey in 12 s
  std::vector<Leg> legs;
  double drift_hpa_per_h = 0.0;
  double noise_hpa = 0.0;
  unsigned seed = 1;
  double tail_s = 60.0;  // recorded after the last leg
};

// The times at which each leg's climb is half done.
std::vector<double> half_times(const Walk& w) {
  std::vector<double> out;
  double t = w.start_s;
  for (const auto& l : w.legs) {
    const double climb_s = std::abs(l.rise_m) / w.climb_mps;
    out.push_back(t + 0.5 * climb_s);
    t += climb_s + l.stay_s;
  }
  return out;
}

core::PressureSeries pressure_of(const Walk& w) {
  double end_s = w.start_s;
  for (const auto& l : w.legs) end_s += std::abs(l.rise_m) / w.climb_mps + l.stay_s;
  std::mt19937 rng(w.seed);
  std::normal_distribution<double> noise(0.0, w.noise_hpa);
  // The hypsometric formula the other way round, at the detector's default 20 deg C.
  const double scale_height_m = 8.314462618 * 293.15 / (9.80665 * 0.0289644);
  core::PressureSeries out;
  for (int i = 0; i / kRate_hz <= end_s + w.tail_s; ++i) {
    const double t = i / kRate_hz;
    double h = 0.0, leg_t = w.start_s;
    for (const auto& l : w.legs) {
      const double climb_s = std::abs(l.rise_m) / w.climb_mps;
      if (climb_s > 0.0) h += l.rise_m * std::clamp((t - leg_t) / climb_s, 0.0, 1.0);
      leg_t += climb_s + l.stay_s;
    }
    const double p = kP0_hpa * std::exp(-h / scale_height_m) + w.drift_hpa_per_h * t / 3600.0 +
                     (w.noise_hpa > 0 ? noise(rng) : 0.0);
    out.push_back({1.7e9 + t, p});
  }
  return out;
}

std::vector<int> targets(const FloorDetection& d) {
  std::vector<int> out;
  for (const auto& c : d.changes) out.push_back(c.to);
  return out;
}

TEST(FloorAltitude, HypsometricFormulaAgreesWithTheStandardAtmosphere) {
  EXPECT_EQ(altitude_above_m(980.0, 980.0, 20.0), 0.0);
  // ICAO standard atmosphere: h = 44330.8 (1 - (p / 1013.25)^0.190263) m at 15 deg C.
  const double icao_m = 44330.8 * (1.0 - std::pow(1000.0 / 1013.25, 0.190263));
  EXPECT_NEAR(altitude_above_m(1000.0, 1013.25, 15.0), icao_m, 0.005 * icao_m);
  // Near sea level at 15 deg C a hectopascal is about 8.43 m; in a heated building at 980 hPa
  // (about 300 m up) 8.76 m, which the fixed 8.43 m/hPa would get 4 % short.
  EXPECT_NEAR(altitude_above_m(999.5, 1000.5, 15.0), 8.43, 0.01);
  EXPECT_NEAR(altitude_above_m(979.5, 980.5, 20.0), 8.76, 0.01);
  EXPECT_LT(altitude_above_m(981.0, 980.0, 20.0), 0.0);  // more pressure: lower
}

TEST(FloorAltitude, CentredMeanAveragesHalfAWindowEitherSide) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, v = {0, 0, 3, 0, 0};
  EXPECT_EQ(centred_mean(t, v, 0.0), v);
  const auto m = centred_mean(t, v, 2.0);  // the sample and its neighbours
  EXPECT_EQ(m, (std::vector<double>{0.0, 1.0, 1.0, 1.0, 0.0}));
}

TEST(FloorDetector, OneStoreyUpAndDownIsTwoChangesAtTheirMidpoints) {
  Walk w;
  w.legs = {{3.0, 60.0}, {-3.0, 60.0}};
  w.noise_hpa = 0.1;
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  ASSERT_EQ(targets(d), (std::vector<int>{1, 0}));
  const auto mid = half_times(w);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(d.changes[i].t_s - 1.7e9, mid[i], 1.5) << i;
  EXPECT_NEAR(d.changes[0].altitude_change_m, 3.0, 0.3);
  EXPECT_EQ(d.changes[0].from, 0);
  // Per sample: 0 before the first change, 1 between them, 0 after.
  ASSERT_EQ(d.floor.size(), d.t_s.size());
  EXPECT_EQ(d.floor.front(), 0);
  EXPECT_EQ(d.floor[static_cast<std::size_t>((mid[0] + 30.0) * kRate_hz)], 1);
  EXPECT_EQ(d.floor.back(), 0);
  EXPECT_EQ(floor_at(d.changes, d.changes[0].t_s + 1.0), 1);
  EXPECT_EQ(floor_at(d.changes, d.changes[0].t_s - 1.0), 0);
}

TEST(FloorDetector, TwoStoreysInOneFlightAreOneChangeOfTwoFloors) {
  Walk w;
  w.legs = {{-6.0, 60.0}, {6.0, 30.0}};
  w.noise_hpa = 0.05;
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  EXPECT_EQ(targets(d), (std::vector<int>{-2, 0}));
}

TEST(FloorDetector, WeatherDriftAndNoiseOnOneFloorAreNoChange) {
  // An hour on one floor while the weather takes 1 hPa (9 m) off, with 0.1 hPa of noise.
  for (const double drift : {-1.0, 1.0}) {
    Walk w;
    w.legs = {{0.0, 3600.0}};
    w.drift_hpa_per_h = drift;
    w.noise_hpa = 0.1;
    w.seed = 7;
    const auto d = detect_floors(pressure_of(w), FloorParams{});
    EXPECT_TRUE(d.changes.empty()) << drift << " hPa/h: " << d.changes.size() << " changes";
    // The altitude did follow the weather: it is not flat.
    EXPECT_GT(std::abs(d.altitude_m.back()), 7.0);
  }
}

TEST(FloorDetector, StoreysAreCountedUnderDrift) {
  // The same climbs spread over an hour of 1 hPa/h drift: each one counts, none is drift.
  Walk w;
  w.legs = {{3.0, 900.0}, {3.0, 900.0}, {-3.0, 900.0}, {-3.0, 900.0}};
  w.drift_hpa_per_h = 1.0;
  w.noise_hpa = 0.1;
  w.seed = 3;
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  EXPECT_EQ(targets(d), (std::vector<int>{1, 2, 1, 0}));
}

TEST(FloorDetector, HalfAStoreyOrALandingIsNotAChange) {
  Walk w;
  w.legs = {{1.5, 120.0}, {-1.5, 60.0}};  // a mezzanine and back
  w.noise_hpa = 0.1;
  EXPECT_TRUE(detect_floors(pressure_of(w), FloorParams{}).changes.empty());
  // Under change_fraction (0.6 x 3.5 = 2.1 m) no, above it yes; with little noise, as 0.1 hPa
  // moves a settled level by up to 0.3 m.
  w.noise_hpa = 0.01;
  w.legs = {{1.9, 60.0}};
  EXPECT_TRUE(detect_floors(pressure_of(w), FloorParams{}).changes.empty());
  w.legs = {{2.3, 60.0}};
  EXPECT_EQ(targets(detect_floors(pressure_of(w), FloorParams{})), std::vector<int>{1});
  // A pause on the landing halfway up a 3.5 m storey: one change, not two.
  w.noise_hpa = 0.1;
  w.legs = {{1.75, 15.0}, {1.75, 60.0}};
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  ASSERT_EQ(targets(d), std::vector<int>{1});
  EXPECT_NEAR(d.changes[0].altitude_change_m, 3.5, 0.3);
}

TEST(FloorDetector, TooMuchNoiseForTheSmoothingIsNotReadAsFloors) {
  // 0.5 hPa (4 m) of noise: smoothed over 4 s it is 0.7 m, never settled within 0.5 m, so
  // nothing is said; the fault is not a flood of false changes.
  Walk w;
  w.legs = {{0.0, 600.0}};
  w.noise_hpa = 0.5;
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  EXPECT_LE(d.changes.size(), 0u);
}

TEST(FloorDetector, TheRecordingsEndClosesItsLastFlight) {
  // It stops 2 s after the top of the stairs, before the altitude has been still for 5 s.
  Walk w;
  w.legs = {{-3.0, 60.0}, {3.0, 2.0}};
  w.tail_s = 0.0;
  w.noise_hpa = 0.05;
  const auto d = detect_floors(pressure_of(w), FloorParams{});
  ASSERT_EQ(targets(d), (std::vector<int>{-1, 0}));
  EXPECT_NEAR(d.changes[1].t_s - 1.7e9, half_times(w)[1], 1.5);
  EXPECT_EQ(d.floor.back(), 0);
  // Stopped a third of the way up (1 m): no change.
  w.legs = {{-3.0, 60.0}, {1.0, 0.5}};
  EXPECT_EQ(targets(detect_floors(pressure_of(w), FloorParams{})), std::vector<int>{-1});
}

TEST(FloorDetector, EmptyAndShortInputs) {
  EXPECT_TRUE(detect_floors({}, FloorParams{}).t_s.empty());
  const auto d = detect_floors({{0.0, 980.0}, {0.1, 979.0}}, FloorParams{});
  EXPECT_EQ(d.floor, (std::vector<int>{0, 0}));  // never settled for 5 s
  EXPECT_TRUE(d.changes.empty());
}

FloorParams load(const std::string& body) {
  return FloorParams::load(config::Ini::parse(body, "t.ini", "."));
}

TEST(FloorParams, LoadsTheSectionAndRejectsBadKeysWithTheirLine) {
  EXPECT_EQ(load("").storey_height_m, 3.5);
  const auto p = load("[floors]\nstorey_height_m = 3\nsettle_s = 8\nair_temperature_c = 5\n");
  EXPECT_EQ(p.storey_height_m, 3.0);
  EXPECT_EQ(p.settle_s, 8.0);
  EXPECT_EQ(p.air_temperature_c, 5.0);
  const auto fails = [&](const std::string& body, const std::string& what) {
    try {
      load(body);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails("[floors]\nstorey_hieght_m = 3\n", "t.ini:2: unknown key 'storey_hieght_m' in [floors]");
  fails("[floors]\nstorey_height_m = 3m\n", "t.ini:2: [floors] storey_height_m");
  fails("[floors]\nstorey_height_m = 0\n", "t.ini:2: [floors] storey_height_m");
  fails("[floors]\nchange_fraction = 0.5\nlevel_fraction = 0.5\n",
        "t.ini:3: [floors] level_fraction (0.500000) must be below change_fraction");
}

}  // namespace
}  // namespace spinpdr::pdr
