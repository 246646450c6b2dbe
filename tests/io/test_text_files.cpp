#include "spinpdr/io/text_files.h"

#include <gtest/gtest.h>

#include <sstream>

#include <iomanip>

#include <cmath>
#include <filesystem>

#include "spinpdr/core/errors.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

TEST(TextFiles, TrackRoundTripsExactly) {
  test::TempDir dir;
  const core::Track track = {{1.25, {0.1, -2.0, 0.3}}, {2.5, {1.0 / 3.0, 4.0, -3.0}}};
  write_track(dir.file("t.txt"), track, "made by a test\nsecond line");
  const auto back = read_track(dir.file("t.txt"));
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].t_s, track[i].t_s);
    EXPECT_EQ(back[i].pose.x(), track[i].pose.x());
    EXPECT_EQ(back[i].pose.y(), track[i].pose.y());
    EXPECT_EQ(back[i].pose.phi(), track[i].pose.phi());
  }
  EXPECT_EQ(test::read_bytes(dir.file("t.txt")).rfind("# made by a test\n# second line\n", 0), 0u);
}

TEST(TextFiles, TumHoldsTheYawQuaternion) {
  test::TempDir dir;
  write_track_tum(dir.file("t.tum"), {{3.0, {1.0, 2.0, M_PI / 2}}});
  const auto text = test::read_bytes(dir.file("t.tum"));
  double t, x, y, z, qx, qy, qz, qw;
  ASSERT_EQ(std::sscanf(text.substr(text.find('\n') + 1).c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf",
                        &t, &x, &y, &z, &qx, &qy, &qz, &qw),
            8);
  EXPECT_EQ(z, 0.0);
  EXPECT_NEAR(qz, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(qw, std::sqrt(0.5), 1e-15);
}

TEST(TextFiles, MalformedLinesAreErrorsWithFileAndLine) {
  test::TempDir dir;
  const auto p = dir.file("bad.txt");
  test::write_bytes(p, "# header\n1 0 0 0\n2 0 x 0\n");
  try {
    read_track(p);
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p + ":3: 'x' is not a finite number"), std::string::npos)
        << e.what();
  }
  test::write_bytes(p, "1 0 0 0\n1 0 0 0\n");
  EXPECT_THROW(read_track(p), core::IoError);  // time must increase
  test::write_bytes(p, "1 0 0\n");
  EXPECT_THROW(read_track(p), core::IoError);
  EXPECT_THROW(read_track(dir.file("missing.txt")), core::IoError);
}

// A byte-order mark (Windows editors) starts a file, and is data anywhere else: an error that
// shows it, as it shows a no-break space between numbers.
TEST(TextFiles, AByteOrderMarkStartsAFileAndIsShownEscapedElsewhere) {
  test::TempDir dir;
  const auto p = dir.file("bom.txt");
  test::write_bytes(p, "\xEF\xBB\xBF# t x y phi\r\n1 0 0 0\r\n");
  EXPECT_EQ(read_track(p).size(), 1u);
  test::write_bytes(p,
                    "\xEF\xBB\xBF"
                    "1 0.5\n2\n");
  EXPECT_EQ(read_steps(p).size(), 2u);
  test::write_bytes(p,
                    "\xEF\xBB\xBF"
                    "1 0 0 0\n");
  EXPECT_EQ(read_waypoints(p).size(), 1u);
  const auto message = [&](const std::string& text) {
    test::write_bytes(p, text);
    try {
      read_track(p);
    } catch (const core::IoError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("1 0 0 0\n\xEF\xBB\xBF"
                    "2 0 0 0\n"),
            p + ":2: '\\ufeff2' is not a finite number");
  EXPECT_EQ(message("1 0 0\xC2\xA0"
                    "0\n"),
            p + ":1: '0\\u00a00' is not a finite number");
}

TEST(TextFiles, NumbersTakeALeadingPlusAndRejectPartWordsAndNonFinite) {
  test::TempDir dir;
  const auto p = dir.file("t.txt");
  test::write_bytes(p, "+1 -2.5 .5 1e-3\n");
  const auto t = read_track(p);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].t_s, 1.0);
  EXPECT_EQ(t[0].pose.x(), -2.5);
  EXPECT_EQ(t[0].pose.y(), 0.5);
  for (const char* bad : {"1 2 3 4x\n", "1 2 3 nan\n", "1 2 3 inf\n", "1 2 3 1e999\n"}) {
    test::write_bytes(p, bad);
    EXPECT_THROW(read_track(p), core::IoError) << bad;
  }
}

TEST(TextFiles, WriteNumbersWritesWhatSetprecisionWrites) {
  const std::initializer_list<double> values = {
      0.0,  -0.0, 1.0 / 3.0, 1700000000.123456789, -2.5e-300, 1e300, 123456789012345678.0,
      M_PI, -1e-5};
  for (const int precision : {6, 15, 17}) {
    std::ostringstream expected, got;
    expected << std::setprecision(precision);
    bool first = true;
    for (const double v : values) {
      expected << (first ? "" : " ") << v;
      first = false;
    }
    expected << '\n';
    write_numbers(got, values, precision);
    EXPECT_EQ(got.str(), expected.str()) << precision;
  }
}

TEST(TextFiles, TrackReaderGivesWhatReadTrackGivesPoseByPose) {
  test::TempDir dir;
  const auto p = dir.file("t.txt");
  test::write_bytes(p, "# c\n\n1 0 0 0\n2 1 0 0.5\n  # indented comment\n3 2 1 1\n");
  TrackReader r(p);
  std::vector<double> times;
  for (core::TimedPose pose; r.next(pose);) times.push_back(pose.t_s);
  EXPECT_EQ(times, (std::vector<double>{1, 2, 3}));
  test::write_bytes(p, "1 0 0 0\n0.5 0 0 0\n");
  TrackReader back(p);
  core::TimedPose pose;
  EXPECT_TRUE(back.next(pose));
  EXPECT_THROW(back.next(pose), core::IoError);  // time does not increase, at line 2
}

TEST(TextFiles, StepsWithAndWithoutLengthAndWaypointsRoundTrip) {
  test::TempDir dir;
  write_steps(dir.file("s.txt"), {{1.0, 0.7}, {1.5, std::nullopt}});
  const auto steps = read_steps(dir.file("s.txt"));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].length_m, 0.7);
  EXPECT_FALSE(steps[1].length_m);
  write_waypoints(dir.file("w.txt"), {{10.0, 1.5, -2.5, 3}});
  const auto w = read_waypoints(dir.file("w.txt"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].floor, 3);
  EXPECT_EQ(w[0].y_m, -2.5);
  // Out of time order is an error at its line; one time twice is not.
  test::write_bytes(dir.file("w.txt"), "# t x y floor\n1 0 0 0\n2 1 0 0\n2 1 0 0\n1.5 2 0 0\n");
  try {
    read_waypoints(dir.file("w.txt"));
    ADD_FAILURE() << "a waypoint earlier than the one before was accepted";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("w.txt:5: time goes back"), std::string::npos) << e.what();
  }
}

TEST(TextFiles, PressureRoundTripsAndBadRowsNameTheirLine) {
  test::TempDir dir;
  write_pressure(dir.file("p.txt"), {{10.0, 980.0779}, {10.1, 980.0791}}, "from a test");
  const auto p = read_pressure(dir.file("p.txt"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].t_s, 10.1);
  EXPECT_EQ(p[1].pressure_hpa, 980.0791);
  const auto fails_at = [&](const std::string& text, const std::string& what) {
    test::write_bytes(dir.file("p.txt"), text);
    try {
      read_pressure(dir.file("p.txt"));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails_at("# t_s pressure_hpa\n1 980\n1 980\n", "p.txt:3: time does not increase");
  fails_at("1 980\n2 -3\n", "p.txt:2: pressure must be positive");
  fails_at("1 980 3\n", "p.txt:1: expected 2 numbers, found 3");
  fails_at("1 98O\n", "p.txt:1: '98O' is not a finite number");
}

TEST(TextFiles, AtomicWriteLeavesNoTemporaryFile) {
  test::TempDir dir;
  write_file_atomically(dir.file("a.json"), "{}");
  write_file_atomically(dir.file("a.json"), "{\"b\": 1}");
  EXPECT_EQ(test::read_bytes(dir.file("a.json")), "{\"b\": 1}");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  EXPECT_THROW(write_file_atomically("/nonexistent-spinpdr/a.json", "x"), core::IoError);
}

TEST(TextFiles, AFailedRenameSaysWhy) {
  test::TempDir dir;
  std::filesystem::create_directory(dir.file("taken"));
  try {
    write_file_atomically(dir.file("taken"), "x");
    ADD_FAILURE() << "no error";
  } catch (const core::IoError& e) {
    // The reason of the rename, not that of removing the temporary file afterwards ("Success").
    EXPECT_NE(std::string(e.what()).find("cannot be moved into place: Is a directory"),
              std::string::npos)
        << e.what();
  }
}

TEST(TextFiles, AtomicTextFileAppearsOnlyOnCommit) {
  test::TempDir dir;
  {
    AtomicTextFile f(dir.file("h.txt"));
    f.stream() << "1 2\n";
    EXPECT_FALSE(std::filesystem::exists(dir.file("h.txt")));
    f.commit();
  }
  EXPECT_EQ(test::read_bytes(dir.file("h.txt")), "1 2\n");
  {
    AtomicTextFile f(dir.file("abandoned.txt"));
    f.stream() << "partial";
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("abandoned.txt")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

}  // namespace
}  // namespace spinpdr::io
