// MRPT's own rawlog-edit (Debian package mrpt-apps) must read what spinpdr writes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "spinpdr/io/rawlog_writer.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

TEST(RawlogEditInterop, ListsEveryImuObservationSpinpdrWrote) {
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "rawlog-edit not found on PATH (Debian package mrpt-apps): interop not checked";
  test::TempDir dir;
  const auto path = dir.file("walk.rawlog");
  const std::size_t n = 2500;
  {
    RawlogWriter w(path, {true, 1, "XSENS"});
    for (const auto& s : test::make_samples(n, 5)) w.write(s);
    w.commit();
  }
  // rawlog-edit 2.5.8 writes the list to a text file named after the input.
  int status = -1;
  const auto out = test::run_command("cd '" + dir.path().string() +
                                         "' && rawlog-edit -q --list-timestamps -i '" + path +
                                         "' --text-file-output list.txt 2>&1",
                                     status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream list(test::read_bytes(dir.file("list.txt")));
  std::string line;
  std::size_t imu = 0, other = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '%') continue;
    if (line.find("CObservationIMU") != std::string::npos &&
        line.find("XSENS") != std::string::npos)
      ++imu;
    else
      ++other;
  }
  EXPECT_EQ(imu, n) << out;
  EXPECT_EQ(other, 0u);
}

}  // namespace
}  // namespace spinpdr::io
