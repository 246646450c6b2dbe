#include "import_test_util.h"

#include <gtest/gtest.h>

#include <fstream>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/imu_reader.h"

namespace spinpdr::test {

std::string data_file(const std::string& name) {
  return std::string(SPINPDR_SOURCE_DIR) + "/tests/data/" + name;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read test file " + path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines,
                 bool final_newline) {
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i)
    text += lines[i] + (i + 1 < lines.size() || final_newline ? "\n" : "");
  write_bytes(path, text);
}

std::vector<core::ImuSample> read_rawlog(const std::string& path, std::string* label) {
  io::ImuReader reader(path);
  std::vector<core::ImuSample> out;
  core::ImuSample s;
  while (reader.next(s)) out.push_back(s);
  EXPECT_FALSE(reader.damage()) << *reader.damage();
  if (label) *label = reader.sensor_label();
  return out;
}

io::ImportReport import_into(const TempDir& dir, io::ImportFormat format, const std::string& input,
                             const io::ImportOptions& options) {
  return io::run_import(format, input, dir.file("out.rawlog"), options);
}

io::ImportOptions options_from(const TempDir& dir, const std::string& ini_text) {
  write_bytes(dir.file("import.ini"), ini_text);
  return io::load_import_options(config::Ini::load(dir.file("import.ini")));
}

}  // namespace spinpdr::test
