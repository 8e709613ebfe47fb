// map_server maps: the input is a map YAML, a line "---PGM---", then the image; both are written
// to scratch files and read with sdk::load_map, as the static_map layer and the simulator do.
#include <string_view>

#include "fuzz_common.hpp"
#include "hanav/sdk/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string_view separator = "\n---PGM---\n";
  const auto at = input.find(separator);
  const std::string image = at == std::string_view::npos ? std::string() : std::string(input.substr(at + separator.size()));
  std::string yaml(input.substr(0, at));
  (void)hanav::fuzz::scratch_file("map.pgm", image);
  const auto yaml_path = hanav::fuzz::scratch_file("map.yaml", yaml);
  (void)hanav::sdk::load_map(yaml_path.string());
  return 0;
}
