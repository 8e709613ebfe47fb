// Scenario YAML (hanav_scenario: 1) through the loader's validation (paths resolve against the
// working directory; the seed corpus names configs/ files that exist).
#include "framework/scenario/scenario.hpp"
#include "fuzz_common.hpp"

// The plugins load before fuzzing starts: what their libraries allocate once at load is not a
// leak of any input.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  (void)hanav::fuzz::registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& registry = hanav::fuzz::registry();
  const auto file = hanav::fuzz::yaml(data, size, HANAV_SOURCE_DIR "/configs/scenarios/fuzz_scenario.yaml");
  if (!file) return 0;
  hanav::framework::Diagnostics diagnostics;
  (void)hanav::framework::scenario::validate_scenario(*file, registry, diagnostics);
  return 0;
}
