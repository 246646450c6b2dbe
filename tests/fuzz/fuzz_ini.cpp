// libFuzzer target: any text as an INI file, parsed and then read by the import options'
// typed section readers (numbers, choices, lists, axis maps, unknown keys and sections).
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/io/import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  spinpdr::fuzz::expect_clean_errors([&] {
    const auto ini = spinpdr::config::Ini::parse(text, "fuzz.ini", "/nonexistent");
    for (const auto& section : ini.sections())
      for (const auto& key : ini.keys(section)) (void)ini.find(section, key);
    (void)spinpdr::io::load_import_options(ini);
  });
  return 0;
}
