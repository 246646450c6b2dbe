#include "spinpdr/batch/batch_config.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/render/options.h"

namespace spinpdr::batch {
namespace {

using config::ConfigError;

const std::string kRunPrefix = "run.";

bool is_run_section(const std::string& s) {
  return s.rfind(kRunPrefix, 0) == 0;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& known,
                       const std::string& open, const std::string& close) {
  const auto near = config::nearest_name(word, known);
  return near.empty() ? "" : " (did you mean " + open + near + close + "?)";
}

// A run's name becomes a folder under OUT and a CSV cell: keep it to plain file-name letters.
void check_run_name(const std::string& name, const std::string& where) {
  const bool plain = !name.empty() && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                              c == '.' || c == '+';
                     });
  if (!plain)
    throw ConfigError(where + ": run name '" + config::shown_text(name) +
                      "' must be letters, digits and . _ - + only (it names a folder)");
}

// Applies `[run.NAME]` keys (`section.key = value`) to a run's INI.
void apply_run_section(const config::Ini& file, const std::string& section, config::Ini& ini) {
  const auto& known = pipeline::known_sections();
  for (const auto& full : file.keys(section)) {
    const auto* v = file.find(section, full);
    const auto dot = full.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == full.size())
      throw ConfigError(v->origin + ": [" + section + "] '" + config::shown_text(full) +
                        "': expected section.key = value (e.g. step_length.k = 0.1)");
    const std::string target = full.substr(0, dot);
    if (std::find(known.begin(), known.end(), target) == known.end())
      throw ConfigError(v->origin + ": [" + section + "] " + full + ": unknown section [" + target +
                        "]" + suggestion(target, known, "[", "]"));
    ini.set(target, full.substr(dot + 1), v->text, v->origin, v->base_dir, v->line);
  }
}

void apply_sets(const std::vector<SetOverride>& sets, config::Ini& ini) {
  const auto& known = pipeline::known_sections();
  for (const auto& s : sets) {
    if (std::find(known.begin(), known.end(), s.section) == known.end())
      throw ConfigError(s.text + ": unknown section [" + s.section + "]" +
                        suggestion(s.section, known, "[", "]"));
    ini.set(s.section, s.key, s.value, s.text);
  }
}

std::vector<std::string> glob_files(const std::string& pattern, const std::string& where) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> files;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  if (rc != 0 && rc != GLOB_NOMATCH)
    throw ConfigError(where + ": [batch] rawlogs: cannot expand '" + pattern + "'");
  std::error_code ec;
  files.erase(std::remove_if(
                  files.begin(), files.end(),
                  [&](const std::string& f) { return !std::filesystem::is_regular_file(f, ec); }),
              files.end());
  if (files.empty())
    throw ConfigError(where + ": [batch] rawlogs: '" + pattern + "' matches no file");
  std::sort(files.begin(), files.end());  // byte order, whatever the locale
  return files;
}

// Every run is loaded before the first one starts, so that a typo in any run fails before
// anything is written.
void load_configs(RunSpec& run) {
  run.config = pipeline::RunConfig::load(run.ini);
  run.render = render::RenderOptions::load(run.ini);
}

struct Planned {
  std::string name;
  std::string rawlog;  ///< from [batch] rawlogs, else empty
};

// The runs `[batch]` names, checked against the [run.*] sections.
std::vector<Planned> plan_runs(const config::Ini& file, std::string& rawlogs_origin,
                               bool& skip_missing) {
  std::vector<std::string> names;
  std::string pattern;
  config::Section s(file, "batch");
  const bool has_runs = s.get_list("runs", names);
  const bool has_glob = s.get("rawlogs", pattern);
  s.get("skip_missing", skip_missing);
  s.finish();
  const std::string where = file.section_origin("batch");
  if (has_runs == has_glob)
    throw ConfigError(where + ": [batch] needs exactly one of runs = a, b, ... and rawlogs = GLOB");
  std::vector<Planned> planned;
  std::map<std::string, std::string> seen;  // name -> what made it
  if (has_runs) {
    const auto* v = file.find("batch", "runs");
    for (const auto& n : names) {
      check_run_name(n, v->origin);
      if (seen.count(n)) throw ConfigError(v->origin + ": [batch] runs: '" + n + "' listed twice");
      seen[n] = v->origin;
      if (!file.has_section(kRunPrefix + n))
        throw ConfigError(v->origin + ": [batch] runs: '" + n + "' has no [run." + n + "] section");
      planned.push_back({n, ""});
    }
  } else {
    const auto* v = file.find("batch", "rawlogs");
    rawlogs_origin = v->origin;
    namespace fs = std::filesystem;
    const fs::path p(pattern);
    const std::string full = p.is_absolute() ? pattern : (fs::path(v->base_dir) / p).string();
    for (const auto& f : glob_files(full, v->origin)) {
      const std::string n = fs::path(f).stem().string();
      if (seen.count(n))
        throw ConfigError(v->origin + ": [batch] rawlogs: two files make run '" + n +
                          "': " + seen[n] + " and " + f);
      seen[n] = f;
      planned.push_back({n, f});
    }
  }
  std::vector<std::string> run_names;
  for (const auto& p : planned) run_names.push_back(p.name);
  for (const auto& sec : file.sections()) {
    if (!is_run_section(sec)) continue;
    const std::string n = sec.substr(kRunPrefix.size());
    if (!seen.count(n))
      throw ConfigError(file.section_origin(sec) + ": [" + sec + "] is no run of this batch" +
                        suggestion(n, run_names, "[run.", "]"));
  }
  return planned;
}

}  // namespace

SetOverride parse_set(const std::string& text) {
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq)
    throw ConfigError("--set " + text + ": expected section.key=value");
  return {text.substr(0, dot), text.substr(dot + 1, eq - dot - 1), text.substr(eq + 1),
          "--set " + text};
}

void apply_sets(config::Ini& ini, const std::vector<std::string>& texts) {
  for (const auto& text : texts) {
    const auto s = parse_set(text);
    ini.set(s.section, s.key, s.value, s.text);
  }
}

BatchSpec load_batch(const std::string& path, const std::vector<SetOverride>& sets) {
  const auto file = config::Ini::load(path);
  std::vector<std::string> known = pipeline::known_sections();
  known.push_back("batch");
  for (const auto& s : file.sections())
    if (is_run_section(s)) known.push_back(s);
  file.check_sections(known);

  config::Ini global = file;
  for (const auto& s : file.sections())
    if (s == "batch" || is_run_section(s)) global.remove_section(s);

  BatchSpec spec;
  spec.config_path = path;
  if (!file.has_section("batch")) {
    for (const auto& s : file.sections())
      if (is_run_section(s))
        throw ConfigError(file.section_origin(s) + ": [" + s +
                          "] needs a [batch] section that lists its run");
    RunSpec run{"", global, {}, {}};
    apply_sets(sets, run.ini);
    load_configs(run);
    run.name = run.config.name;
    spec.runs.push_back(std::move(run));
    return spec;
  }
  std::string rawlogs_origin;
  for (const auto& p : plan_runs(file, rawlogs_origin, spec.skip_missing)) {
    RunSpec run{p.name, global, {}, {}};
    if (!p.rawlog.empty())
      run.ini.set("input", "rawlog", p.rawlog, rawlogs_origin + " ([batch] rawlogs)");
    if (file.has_section(kRunPrefix + p.name))
      apply_run_section(file, kRunPrefix + p.name, run.ini);
    apply_sets(sets, run.ini);
    load_configs(run);
    run.config.name = p.name;
    spec.runs.push_back(std::move(run));
  }
  return spec;
}

std::string missing_input(const pipeline::RunConfig& cfg) {
  const bool source = !cfg.input.source.empty();
  const std::string& path = source ? cfg.input.source : cfg.input.rawlog;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return "";
  // Normalised: "../../../shared" in a message hides which folder is missing.
  return std::string(source ? "input.source " : "input.rawlog ") +
         std::filesystem::path(path).lexically_normal().string() + " does not exist";
}

std::string describe_run(const RunSpec& spec) {
  std::ostringstream o;
  for (const auto& section : spec.ini.sections()) {
    for (const auto& key : spec.ini.keys(section)) {
      const auto* v = spec.ini.find(section, key);
      o << section << '.' << key << " = " << v->text << "  ; " << v->origin << '\n';
    }
  }
  return o.str();
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto k =
      slash == std::string::npos ? std::nullopt : config::parse_integer(text.substr(0, slash));
  const auto n =
      slash == std::string::npos ? std::nullopt : config::parse_integer(text.substr(slash + 1));
  if (!k || !n) throw ConfigError("--shard " + text + ": expected K/N, e.g. 0/4");
  if (*n < 1 || *k < 0 || *k >= *n)
    throw ConfigError("--shard " + text + ": K must be in 0.." + std::to_string(*n - 1) +
                      " and N at least 1");
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::vector<std::size_t> shard_indices(std::size_t n_runs, const std::optional<Shard>& shard) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < n_runs; ++i)
    if (!shard || static_cast<int>(i % static_cast<std::size_t>(shard->count)) == shard->index)
      v.push_back(i);
  return v;
}

}  // namespace spinpdr::batch
