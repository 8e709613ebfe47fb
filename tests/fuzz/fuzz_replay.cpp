// ETH/UCY pedestrian files (frame id x y rows) through sdk::load_eth_ucy, as replay scenarios read them.
#include "fuzz_common.hpp"
#include "hanav/sdk/eth_ucy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = hanav::fuzz::scratch_file("replay.txt", std::string(reinterpret_cast<const char*>(data), size));
  hanav::sdk::PedestrianTable table;
  (void)hanav::sdk::load_eth_ucy(path.string(), table);
  return 0;
}
