// Minimal PNG encoder (8-bit grayscale or RGB, zlib-compressed), for pictures embedded in SVGs
// and reports. Format: PNG specification (W3C, 2003), chunks IHDR/IDAT/IEND with CRC-32.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hanav::framework::render {

// `pixels` row-major, top row first; `channels` 1 (gray) or 3 (RGB).
std::vector<std::uint8_t> encode_png(const std::vector<std::uint8_t>& pixels, unsigned width, unsigned height,
                                     unsigned channels);
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace hanav::framework::render
