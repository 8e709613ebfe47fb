// Reading ETH/UCY pedestrian files: rows `frame person_id x y` (tab or space separated, x and y in
// metres), as distributed with Social GAN (datasets/README.md in configs/scenarios/data/eth_ucy).
//
// What it is for: the simulator (to know who appears when) and the `replay` human model (to follow
// one person) read the same file the same way. Header-only, cold code (allocates, reads files).
//
//   hanav::sdk::PedestrianTable table;
//   if (hanav::Status s = hanav::sdk::load_eth_ucy("biwi_eth.txt", table); !s) return s;
//   for (const auto& [id, track] : table.tracks) { ... track.front().frame ... }
//
// A malformed row (not four numbers, non-finite values, a person id that is not a whole number,
// frames of one person not increasing) is an error naming the file and line, and so are values
// beyond the limits below (positions within ±kMaxPedestrianCoordinate m, frames in
// [0, kMaxPedestrianFrame], at most kMaxPedestrianRows rows): nothing a file says is used blindly.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hanav/status.hpp"

namespace hanav::sdk {

inline constexpr double kMaxPedestrianCoordinate = 1e6;  // m
inline constexpr double kMaxPedestrianFrame = 1e9;
inline constexpr long kMaxPedestrianRows = 10'000'000;

struct PedestrianRow {
  double frame = 0.0;
  double x = 0.0;
  double y = 0.0;
};

struct PedestrianTable {
  std::map<int, std::vector<PedestrianRow>> tracks;  // person id -> rows in frame order
};

inline Status load_eth_ucy(const std::string& file, PedestrianTable& out) {
  {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) return Status::invalid(file + ": is a directory, not a pedestrian file");
  }
  std::ifstream in(file);
  if (!in) return Status::invalid(file + ": cannot open the pedestrian file");
  out.tracks.clear();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(line);
    double frame = 0.0, id = 0.0, x = 0.0, y = 0.0;
    std::string rest;
    if (!(row >> frame >> id >> x >> y) || (row >> rest)) {
      return Status::invalid(file + ":" + std::to_string(number) + ": expected four numbers 'frame person_id x y'");
    }
    if (!std::isfinite(frame) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(id) || id != std::floor(id) ||
        id < 0.0 || id > 1e9) {
      return Status::invalid(file + ":" + std::to_string(number) +
                                      ": values must be finite and the person id a non-negative whole number");
    }
    if (std::fabs(x) > kMaxPedestrianCoordinate || std::fabs(y) > kMaxPedestrianCoordinate || frame < 0.0 ||
        frame > kMaxPedestrianFrame) {
      return Status::invalid(file + ":" + std::to_string(number) + ": x and y must be within ±1e6 m and the frame in [0, 1e9]");
    }
    if (number > kMaxPedestrianRows) {
      return Status::invalid(file + ":" + std::to_string(number) + ": more than 10000000 lines (the limit of a pedestrian file)");
    }
    std::vector<PedestrianRow>& track = out.tracks[static_cast<int>(id)];
    if (!track.empty() && frame <= track.back().frame) {
      return Status::invalid(file + ":" + std::to_string(number) + ": frames of person " +
                                      std::to_string(static_cast<int>(id)) + " do not increase");
    }
    track.push_back({frame, x, y});
  }
  if (out.tracks.empty()) return Status::invalid(file + ": no rows");
  return Status::ok();
}

}  // namespace hanav::sdk
