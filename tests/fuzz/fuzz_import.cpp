// libFuzzer targets for the four importers, one binary each (SPINPDR_FUZZ_FORMAT picks the
// importer at compile time). The csv target reads its options from the input too: the bytes
// before a line "----" are the INI (its [csv] section), the rest the data; without that line
// the whole input is data read with the Fusion AHRS options.
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "spinpdr/io/import.h"

namespace {

using namespace spinpdr;

constexpr const char* kDefaultCsvIni =
    "[csv]\ntime_column = Time (s)\nacc_columns = Accelerometer X (g), Accelerometer Y (g), "
    "Accelerometer Z (g)\nacc_unit = g\ngyr_columns = Gyroscope X (deg/s), Gyroscope Y (deg/s), "
    "Gyroscope Z (deg/s)\ngyr_unit = deg/s\nmag_columns = Magnetometer X (uT), Magnetometer Y "
    "(uT), Magnetometer Z (uT)\n";

void import_one(const std::string& path, const std::string& ini_text) {
  io::ImportReport report;
  std::uint64_t n = 0;
  io::SampleSink sink(report, [&](const core::ImuSample&) { ++n; });
#if SPINPDR_FUZZ_FORMAT == 0
  const auto ini = config::Ini::parse(ini_text, "fuzz.ini", "/nonexistent");
  io::import_csv(path, io::load_csv_options(ini), sink, report);
#elif SPINPDR_FUZZ_FORMAT == 1
  (void)ini_text;
  (void)io::import_ipin(path, io::IpinImportOptions{}, sink, report);
#elif SPINPDR_FUZZ_FORMAT == 2
  (void)ini_text;
  io::import_xsens(path, io::XsensImportOptions{}, sink, report);
#else
  (void)ini_text;
  (void)io::import_oxford(path, io::OxfordImportOptions{}, sink, report);
#endif
  (void)io::issue_warnings(report);
  (void)io::format_import_report(report);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file(".txt");
  std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string ini_text = kDefaultCsvIni;
  if (SPINPDR_FUZZ_FORMAT == 0) {
    const auto cut = bytes.find("\n----\n");
    if (cut != std::string::npos) {
      ini_text = bytes.substr(0, cut + 1);
      bytes.erase(0, cut + 6);
    }
  }
  const std::string& path =
      file.write(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  fuzz::expect_clean_errors([&] { import_one(path, ini_text); });
  return 0;
}
