#pragma once
#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/io/import.h"
#include "test_support.h"

namespace spinpdr::test {

/// A committed excerpt under tests/data/.
std::string data_file(const std::string& name);
/// The lines of a text file, without end-of-line characters.
std::vector<std::string> read_lines(const std::string& path);
/// Writes lines with '\n' after each, or after all but the last when !final_newline.
void write_lines(const std::string& path, const std::vector<std::string>& lines,
                 bool final_newline = true);
/// Every IMU sample of a rawlog, in order; the sensor label into *label when given.
std::vector<core::ImuSample> read_rawlog(const std::string& path, std::string* label = nullptr);
/// Imports `input` to dir/out.rawlog and returns the report.
io::ImportReport import_into(const TempDir& dir, io::ImportFormat format, const std::string& input,
                             const io::ImportOptions& options = {});
/// Options parsed from INI text (written to dir/import.ini, so messages name that file).
io::ImportOptions options_from(const TempDir& dir, const std::string& ini_text);

}  // namespace spinpdr::test
