// Fuzz target: the scenario loader (YAML -> Scenario, then validation), as
// `dvlc-world check` and every run apply it to a hidden scenario file.
// Nothing may crash, hang or throw; a failed load has file:line errors; an
// accepted scenario written back by the scenario writer loads again.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_writer.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc::sim;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;  // scenario files are small; yaml-cpp is not linear on deep nesting
  const std::string text(reinterpret_cast<const char*>(data), size);
  const LoadResult r = load_scenario_text(text, "fuzz.yaml");
  if (!r.ok()) {
    const std::string e = r.error_text();
    FUZZ_CHECK(e.rfind("fuzz.yaml:", 0) == 0);
    return 0;
  }
  const std::string again = write_scenario_yaml(r.scenario);
  const LoadResult r2 = load_scenario_text(again, "again.yaml");
  if (!r2.ok()) std::fprintf(stderr, "%s\n---\n%s\n", r2.error_text().c_str(), again.c_str());
  FUZZ_CHECK(r2.ok());
  FUZZ_CHECK(write_scenario_yaml(r2.scenario) == again);
  return 0;
}
