// Pipeline YAML (hanav_pipeline: 1) through the validator every command uses.
#include "framework/config/pipeline.hpp"
#include "fuzz_common.hpp"

// The plugins load before fuzzing starts: what their libraries allocate once at load is not a
// leak of any input.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  (void)hanav::fuzz::registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& registry = hanav::fuzz::registry();
  const auto file = hanav::fuzz::yaml(data, size, "fuzz_pipeline.yaml");
  if (!file) return 0;
  hanav::framework::Diagnostics diagnostics;
  (void)hanav::framework::validate_pipeline(*file, registry, diagnostics);
  return 0;
}
