#include "run_files.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "spinpdr/io/errors.h"

namespace spinpdr::report::detail {
namespace {

// Parses the numbers of one line; false when any field is not a number.
bool parse_numbers(const std::string& line, char separator, std::vector<double>& out) {
  out.clear();
  const char* p = line.c_str();
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\r' || (separator != ' ' && *p == separator)) ++p;
    if (*p == '\0') return true;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) return false;
    out.push_back(v);
    p = end;
  }
}

std::vector<std::vector<double>> read_table(const std::string& path, std::size_t columns,
                                            char separator, bool header) {
  std::ifstream in(path);
  if (!in) throw io::IoError(path, "cannot be opened");
  std::vector<std::vector<double>> cols(columns);
  std::string line;
  std::vector<double> row;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (header && n == 1) continue;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!parse_numbers(line, separator, row) || row.size() < columns)
      throw io::IoError(path + ":" + std::to_string(n),
                        "expected " + std::to_string(columns) + " numbers, got '" + line + "'");
    for (std::size_t c = 0; c < columns; ++c) cols[c].push_back(row[c]);
  }
  return cols;
}

}  // namespace

std::vector<std::vector<double>> read_columns(const std::string& path, std::size_t columns) {
  return read_table(path, columns, ' ', false);
}

std::vector<std::vector<double>> read_csv_columns(const std::string& path, std::size_t columns) {
  return read_table(path, columns, ',', true);
}

// The particle filter's `snapshot t_s x_m y_m phi_rad weight` lines, grouped by snapshot.
std::vector<render::ParticleSnapshot> read_particles(const std::string& path) {
  const auto c = read_columns(path, 6);
  std::vector<render::ParticleSnapshot> out;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    if (i == 0 || c[0][i] != c[0][i - 1]) out.push_back({c[1][i], {}});
    out.back().particles.push_back({c[2][i], c[3][i], c[4][i], c[5][i]});
  }
  return out;
}

std::vector<AlgorithmStatus> algorithms_of(const nlohmann::ordered_json& metrics) {
  std::vector<AlgorithmStatus> out;
  const auto it = metrics.find("algorithms");
  if (it == metrics.end() || !it->is_object()) return out;
  for (auto a = it->begin(); a != it->end(); ++a)
    out.push_back({a.key(), a->is_object() && a->value("status", "") == "ok"});
  return out;
}

}  // namespace spinpdr::report::detail
