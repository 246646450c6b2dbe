// A misspelt key in any section of the demo's INI fails when the INI is loaded, whether or not
// the algorithm that reads the section runs: in a single run, in --dry-run and in a batch,
// before any run has started or written anything, with file:line and the key meant.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/config/ini.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

// One misspelling per section a run or batch INI may have, with a value that is valid for the
// key meant, so that the unknown key is the only problem.
struct Typo {
  std::string section, typo, meant, value;
};

const std::vector<Typo>& typos() {
  static const std::vector<Typo> all = {
      {"input", "sensor_labl", "sensor_label", "IMU"},
      {"sensor", "declination", "declination_deg", "0"},
      {"heading", "referenc", "reference", "spincal"},
      {"step_detection", "min_interval", "min_interval_s", "0.4"},
      {"step_length", "weinberg", "weinberg_k", "0.42"},
      {"spin_calibration", "min_rate", "min_rate_dps", "45"},
      {"madgwick", "betta", "beta", "0.1"},
      {"mahony", "kpp", "kp", "0.03"},
      {"heuristic", "direction", "directions", "4"},
      {"spincal3d", "fallbak", "fallback", "none"},
      {"fused", "mag_noise", "mag_noise_deg", "20"},
      {"walk_start", "min_step", "min_steps", "20"},
      {"smoothed", "huber", "huber_deg", "10"},
      {"gridded", "straight_step", "straight_steps", "6"},
      {"render", "width", "width_px", "1200"},
      {"particle_filter", "enable", "enabled", "false"},
      {"perturb", "heading_bias", "heading_bias_deg", "0"},
      {"output", "sample_rate", "sample_rate_hz", "10"},
      {"evaluation", "closd", "closed", "auto"},
  };
  return all;
}

std::string demo_text() {
  return test::read_bytes(std::string(SPINPDR_SOURCE_DIR) + "/config_ini/demo.ini");
}

// The demo batch without [batch] and [run.*]: a single run on the paper loop.
std::string single_run_text() {
  std::string text = demo_text();
  const auto batch = text.find("\n[batch]\n");
  const auto input = text.find("\n[input]\n");
  EXPECT_TRUE(batch != std::string::npos && input != std::string::npos && batch < input);
  text.erase(batch + 1, input - batch);
  const std::string header = "[input]\n";
  text.insert(text.find(header) + header.size(), "rawlog = ../rawlogs/paper_loop150.rawlog\n");
  return text;
}

// `line` right below the header of [section] (or at the end, under a new header); returns
// the line number it lands on.
int insert_in_section(std::string& text, const std::string& section, const std::string& line) {
  const std::string header = "[" + section + "]\n";
  auto at = text.find("\n" + header);
  if (at == std::string::npos) {
    if (text.back() != '\n') text += '\n';
    text += header;
    at = text.size();
  } else {
    at += 1 + header.size();
  }
  text.insert(at, line + "\n");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// A copy of the project's layout: config_ini/NAME.ini beside a link to the committed rawlogs,
// so that the demo's relative paths hold.
struct Layout {
  test::TempDir dir;
  Layout() {
    fs::create_directories(dir.file("config_ini"));
    fs::create_directory_symlink(std::string(SPINPDR_SOURCE_DIR) + "/rawlogs", dir.file("rawlogs"));
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = dir.file("config_ini/" + name);
    test::write_bytes(path, text);
    return path;
  }
};

std::string load_error(const std::string& path, const std::vector<SetOverride>& sets) {
  try {
    load_batch(path, sets);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

std::string expected(const std::string& path, int line, const Typo& t) {
  return path + ":" + std::to_string(line) + ": unknown key '" + t.typo + "' in [" + t.section +
         "] (did you mean '" + t.meant + "'?)";
}

// With every algorithm the section could be for, and with one that reads none of them.
const std::vector<std::vector<SetOverride>> kSelections = {
    {}, {parse_set("heading.algorithms=magnetic"), parse_set("heading.reference=magnetic")}};

// Writes `text` with `line` added to [section] as config_ini/NAME and expects the typo `t`
// to fail the load on that line, whichever algorithms run.
void expect_fails_at_load(const Layout& layout, const std::string& name, std::string text,
                          const std::string& section, const std::string& line, const Typo& t) {
  SCOPED_TRACE("[" + t.section + "] " + t.typo + " in [" + section + "] of " + name);
  const int at = insert_in_section(text, section, line);
  const std::string path = layout.write(name, text);
  for (const auto& sets : kSelections)
    EXPECT_EQ(load_error(path, sets), expected(path, at, t)) << "selection " << sets.size();
}

TEST(Typos, InEverySectionOfASingleRunFailAtLoadWhateverRuns) {
  const Layout layout;
  for (const auto& t : typos())
    expect_fails_at_load(layout, "single.ini", single_run_text(), t.section,
                         t.typo + " = " + t.value, t);
}

TEST(Typos, InEverySectionOfABatchFailAtLoadWhateverRuns) {
  const Layout layout;
  std::vector<Typo> all = typos();
  all.push_back({"batch", "skip_missng", "skip_missing", "false"});
  for (const auto& t : all)
    expect_fails_at_load(layout, "demo.ini", demo_text(), t.section, t.typo + " = " + t.value, t);
}

TEST(Typos, InTheLastRunsOwnSectionFailBeforeTheFirstRunStarts) {
  const Layout layout;
  for (const auto& t : typos())
    expect_fails_at_load(layout, "demo.ini", demo_text(), "run.xsens_k_calibration_test1",
                         t.section + "." + t.typo + " = " + t.value, t);
}

// Through the command line: exit 1, the message, and nothing written.
struct CliResult {
  int exit_code = -1;
  std::string output;
};

CliResult spinpdr(const std::string& args) {
  int status = 0;
  CliResult r;
  r.output = test::run_command(std::string(SPINPDR_EXE) + " " + args + " 2>&1", status);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Typos, OnTheCommandLineExitOneWithTheMessageAndWriteNothing) {
  const Layout layout;
  const Typo madgwick = typos()[6];
  const Typo spin = typos()[5];
  ASSERT_EQ(madgwick.section, "madgwick");
  ASSERT_EQ(spin.section, "spin_calibration");
  // The case: the second run of the batch sets madgwick.betta, and madgwick is not run.
  std::string batch = demo_text();
  const int run_line = insert_in_section(batch, "run.xsens_k_calibration_test1",
                                         "madgwick.betta = " + madgwick.value);
  const std::string batch_ini = layout.write("demo.ini", batch);
  std::string single = single_run_text();
  const int single_line = insert_in_section(single, spin.section, spin.typo + " = " + spin.value);
  const std::string single_ini = layout.write("single.ini", single);

  const std::string out = layout.dir.file("out");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"run " + batch_ini + " --quiet --out " + out, expected(batch_ini, run_line, madgwick)},
      {"run " + batch_ini + " --quiet --set heading.algorithms=magnetic --out " + out,
       expected(batch_ini, run_line, madgwick)},
      {"run " + batch_ini + " --dry-run --out " + out, expected(batch_ini, run_line, madgwick)},
      {"run " + single_ini + " --quiet --out " + out, expected(single_ini, single_line, spin)},
      {"run " + single_ini + " --dry-run --out " + out, expected(single_ini, single_line, spin)},
  };
  for (const auto& c : cases) {
    const auto r = spinpdr(c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": wrote " << out;
  }
}

}  // namespace
}  // namespace spinpdr::batch
