// libFuzzer target: any bytes as a rawlog, through ImuReader (spinpdr run) and
// summarize_rawlog (spinpdr info).
#include <cstdint>

#include "fuzz_support.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static spinpdr::fuzz::InputFile file(".rawlog");
  const std::string& path = file.write(data, size);
  spinpdr::fuzz::expect_clean_errors([&] {
    spinpdr::io::ImuReader reader(path);
    spinpdr::core::ImuSample s;
    while (reader.next(s)) {
    }
    if (reader.samples_read() == 0) (void)reader.no_imu_message();
  });
  spinpdr::fuzz::expect_clean_errors([&] {
    const auto summary = spinpdr::io::summarize_rawlog(path);
    (void)spinpdr::io::format_summary(summary);
    (void)spinpdr::io::summary_to_json(summary).dump();
  });
  return 0;
}
