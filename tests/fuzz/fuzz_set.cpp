// `--set key.path=value` overrides: each input line is one override, applied to the shipped cohan
// pipeline and validated, as `hanav validate configs/pipelines/cohan.yaml --set ...` does.
#include <sstream>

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
  static const std::optional<hanav::framework::YamlFile> base = [] {
    hanav::framework::Diagnostics d;
    return hanav::framework::load_yaml_file(HANAV_SOURCE_DIR "/configs/pipelines/cohan.yaml", d);
  }();
  if (!base) return 0;
  hanav::framework::Diagnostics diagnostics;
  std::vector<hanav::framework::Override> overrides;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && overrides.size() < 16;) {
    hanav::framework::Override o;
    if (hanav::framework::parse_override(line, o, diagnostics)) overrides.push_back(o);
  }
  hanav::framework::YamlFile file{base->path, YAML::Clone(base->root), {}};
  hanav::framework::apply_overrides(file, overrides, diagnostics);
  (void)hanav::framework::validate_pipeline(file, registry, diagnostics);
  return 0;
}
