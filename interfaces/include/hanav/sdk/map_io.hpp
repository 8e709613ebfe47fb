// Reading ROS map_server maps (a YAML file and a PGM image) into a `Costmap` of Nav2 cost values.
//
// What it is for: layers and tools that start from a saved map (`static_map`, the simulator, the
// map viewer) read it here, so every part of hanav reads a map the same way Nav2's map_server does.
// Header-only, but it uses yaml-cpp: a target that includes it must link `yaml-cpp`
// (`target_link_libraries(<target> PRIVATE yaml-cpp)`).
//
//   const hanav::sdk::MapLoadResult map = hanav::sdk::load_map("/maps/office.yaml");
//   if (!map.status) return map.status;           // "<file>:<line>:<col>: <what> (key 'origin')"
//   const std::uint8_t c = map.grid.cost_at(1.0, 2.0);
//
// The YAML (ecosystem.md §6.2; navigation2 `nav2_map_server/src/map_io.cpp` loadMapYaml):
//
//   image: office.pgm          # required; relative paths are relative to the YAML file's folder
//   resolution: 0.05           # required; m per pixel, > 0
//   origin: [-10.0, -10.0, 0]  # required; [x, y, yaw] of the lower-left pixel's lower-left corner
//   negate: 0                  # required; 0 or 1 (true/false accepted, as Nav2 does)
//   occupied_thresh: 0.65      # required; 0 <= free_thresh < occupied_thresh <= 1
//   free_thresh: 0.196         # required
//   mode: trinary              # optional; trinary (default) | scale | raw
//
// The required set is Nav2's, so a file that loads here loads in Nav2. Unknown and duplicate keys
// are errors (Nav2 ignores them; a misspelt `negat: 1` should not be silently dropped).
// `yaw` is returned in `MapMetadata::origin_yaw` but a `Costmap` is axis-aligned: callers decide
// what to do with a non-zero yaw (Nav2's costmap ignores it; `static_map` warns).
//
// The image: binary PGM `P5` or ASCII `P2`, maxval 1..255, `#` comments in the header. Each pixel
// value v becomes shade = v / maxval and the occupancy probability p = 1 - shade, or p = shade when
// `negate` is set. Then, per mode (map_io.cpp loadMapFromFile; the comparisons are Nav2's strict
// ones, `occupied_thresh < p` and `p < free_thresh`, not >= / <=):
//
//   trinary  p > occupied_thresh -> 254 (lethal); p < free_thresh -> 0 (free); else 255 (unknown).
//   scale    p > occupied_thresh -> 254; p < free_thresh -> 0; else
//            round((p - free_thresh) / (occupied_thresh - free_thresh) * 252), i.e. linearly onto
//            0..252 (Nav2 maps onto occupancy 0..100; we map straight onto the non-obstacle cost
//            range so 253/254/255 keep their meaning). PGM has no alpha, so nothing is unknown.
//   raw      the pixel is the cost itself: round(shade * 255) (v as is when maxval is 255);
//            `negate` and the thresholds are ignored. Unlike Nav2's raw mode (where 0..100 are
//            occupancy percentages) a hanav raw map stores Nav2 costs: 0 free, 1..252 graded,
//            253 inscribed, 254 lethal, 255 unknown.
//
// Image row 0 is the top of the map, so rows are flipped: grid row 0 is the bottom image row and
// the grid origin is the lower-left corner (costmap.hpp).
//
// Errors: every message starts with the file it is about, `<file>: <what>`; a problem with a YAML
// key gives `<file>:<line>:<col>: <what> (key '<key>')`, 1-based. All YAML problems are reported
// together, one per line. A missing file is kNotFound, anything else kInvalidArgument (a
// directory, an image of more than kMaxMapCells pixels too). Nothing throws.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/status.hpp"

namespace hanav::sdk {

// The largest image a map may have (8192 x 8192 pixels: 410 m square at 5 cm); a bigger one is
// refused before anything is allocated. The origin's x and y must lie within ±1e6 m.
inline constexpr std::uint64_t kMaxMapCells = std::uint64_t{1} << 26;

enum class MapMode : std::uint8_t { kTrinary = 0, kScale, kRaw };

constexpr const char* to_string(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary: return "trinary";
    case MapMode::kScale: return "scale";
    case MapMode::kRaw: return "raw";
  }
  return "unknown";
}

// What the YAML says, plus the image size once it has been read.
struct MapMetadata {
  std::string yaml_path;      // as passed to load_map
  std::string image_path;     // resolved: absolute, or relative to the working directory
  MapMode mode = MapMode::kTrinary;
  double resolution = 0.05;   // m per cell
  double origin_x = 0.0;      // m, lower-left corner of the lower-left pixel
  double origin_y = 0.0;
  double origin_yaw = 0.0;    // rad; not applied to the grid (see the header comment)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  unsigned width = 0;         // pixels = cells
  unsigned height = 0;
};

// A grey image as stored: row-major, row 0 = top row of the file.
struct GrayImage {
  unsigned width = 0;
  unsigned height = 0;
  unsigned maxval = 255;
  std::vector<std::uint8_t> pixels;
};

struct MapLoadResult {
  Status status;
  Costmap grid;      // Nav2 costs, row 0 = bottom of the map; empty unless status is ok
  MapMetadata meta;
};

namespace map_io_detail {

inline std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0 || mark.column < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

inline std::string key_problem(const std::string& file, const YAML::Mark& at, const std::string& key,
                               const std::string& what) {
  return location(file, at) + ": " + what + " (key '" + key + "')";
}
inline std::string key_problem(const std::string& file, const YAML::Node& at, const std::string& key,
                               const std::string& what) {
  return key_problem(file, at.Mark(), key, what);
}

inline void add_problem(std::string& problems, const std::string& line) {
  if (!problems.empty()) problems += '\n';
  problems += line;
}

inline bool decode_finite(const YAML::Node& node, double& out) {
  return node.IsScalar() && YAML::convert<double>::decode(node, out) && std::isfinite(out);
}

// Printable form of up to two bytes, for "found 'xy'" messages.
inline std::string printable(const std::string& data, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n && i < data.size(); ++i) {
    const auto c = static_cast<unsigned char>(data[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  return out;
}

// Cursor over a PGM file's bytes: whitespace, `#` comments (to end of line) and unsigned numbers.
class PgmCursor {
 public:
  explicit PgmCursor(const std::string& data) : data_(data) {}

  void skip_space_and_comments() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        return;
      }
    }
  }
  // Reads an unsigned decimal number of at most 9 digits. On failure `error` says what was found.
  bool read_number(unsigned& value, std::string& error) {
    skip_space_and_comments();
    if (pos_ >= data_.size()) {
      error = "unexpected end of file";
      return false;
    }
    std::size_t digits = 0;
    std::uint64_t v = 0;
    while (pos_ < data_.size() && data_[pos_] >= '0' && data_[pos_] <= '9') {
      v = v * 10 + static_cast<unsigned>(data_[pos_] - '0');
      ++pos_;
      if (++digits > 9) {
        error = "number too large";
        return false;
      }
    }
    if (digits == 0) {
      error = "found '" + printable(data_.substr(pos_), 1) + "'";
      return false;
    }
    value = static_cast<unsigned>(v);
    return true;
  }
  [[nodiscard]] std::size_t position() const { return pos_; }
  void advance(std::size_t n) { pos_ += n; }
  [[nodiscard]] std::size_t remaining() const { return data_.size() - pos_; }
  [[nodiscard]] bool at_end() const { return pos_ >= data_.size(); }
  [[nodiscard]] char peek() const { return data_[pos_]; }

 private:
  const std::string& data_;
  std::size_t pos_ = 0;
};

}  // namespace map_io_detail

// Parses the map YAML into `meta` (everything but width and height). Does not read the image.
inline Status read_map_yaml(const std::string& yaml_path, MapMetadata& meta) {
  namespace d = map_io_detail;
  meta = MapMetadata{};
  meta.yaml_path = yaml_path;
  {
    std::error_code ec;
    if (std::filesystem::is_directory(yaml_path, ec)) return Status::invalid(yaml_path + ": is a directory, not a map YAML file");
    std::ifstream probe(yaml_path);
    if (!probe) return Status::not_found(yaml_path + ": cannot open map file (" + std::strerror(errno) + ")");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::ParserException& e) {
    return Status::invalid(d::location(yaml_path, e.mark) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    return Status::invalid(yaml_path + ": cannot read YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    return Status::invalid(d::location(yaml_path, root.Mark()) +
                           ": expected a map with the keys image, resolution, origin, negate, "
                           "occupied_thresh, free_thresh and optionally mode");
  }

  static constexpr const char* kRequired[] = {"image",           "resolution",  "origin", "negate",
                                              "occupied_thresh", "free_thresh"};
  std::string problems;
  std::set<std::string> seen;
  bool have_occupied = false;
  bool have_free = false;
  YAML::Mark free_mark = YAML::Mark::null_mark();
  for (const auto& entry : root) {
    const YAML::Node& key_node = entry.first;
    const YAML::Node& value = entry.second;
    const std::string key = key_node.IsScalar() ? key_node.Scalar() : std::string("<non-scalar>");
    if (!seen.insert(key).second) {
      d::add_problem(problems, d::key_problem(yaml_path, key_node, key, "duplicate key"));
      continue;
    }
    if (key == "image") {
      if (!value.IsScalar() || value.Scalar().empty()) {
        d::add_problem(problems, d::key_problem(yaml_path, value, key, "expected the image file name"));
      } else {
        std::filesystem::path image(value.Scalar());
        if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
        meta.image_path = image.lexically_normal().string();
      }
    } else if (key == "resolution") {
      if (!d::decode_finite(value, meta.resolution) || meta.resolution <= 0.0)
        d::add_problem(problems, d::key_problem(yaml_path, value, key, "expected a number > 0 (m per pixel)"));
    } else if (key == "origin") {
      double xyz[3] = {0.0, 0.0, 0.0};
      bool ok = value.IsSequence() && value.size() == 3;
      std::size_t bad = 3;  // the element that is not a finite number
      for (std::size_t i = 0; ok && i < 3; ++i) {
        ok = d::decode_finite(value[i], xyz[i]) && std::fabs(xyz[i]) <= 1e6;
        if (!ok) bad = i;
      }
      if (!ok) {
        std::string got;
        if (!value.IsSequence()) {
          got = "";
        } else if (value.size() != 3) {
          got = " (got " + std::to_string(value.size()) + " elements)";
        } else {
          got = " (element " + std::to_string(bad) + ", '" + (value[bad].IsScalar() ? value[bad].Scalar() : std::string("a list")) +
                "', is not a finite number within ±1e6)";
        }
        d::add_problem(problems,
                       d::key_problem(yaml_path, value, key, "expected a list of exactly 3 numbers [x, y, yaw]" + got));
      } else {
        meta.origin_x = xyz[0];
        meta.origin_y = xyz[1];
        meta.origin_yaw = xyz[2];
      }
    } else if (key == "negate") {
      int as_int = 0;
      bool as_bool = false;
      if (value.IsScalar() && YAML::convert<int>::decode(value, as_int) && (as_int == 0 || as_int == 1)) {
        meta.negate = as_int == 1;
      } else if (value.IsScalar() && YAML::convert<bool>::decode(value, as_bool)) {
        meta.negate = as_bool;
      } else {
        d::add_problem(problems, d::key_problem(yaml_path, value, key, "expected 0 or 1"));
      }
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      double& target = key == "occupied_thresh" ? meta.occupied_thresh : meta.free_thresh;
      if (!d::decode_finite(value, target) || target < 0.0 || target > 1.0) {
        d::add_problem(problems, d::key_problem(yaml_path, value, key, "expected a probability in [0, 1]"));
      } else if (key == "occupied_thresh") {
        have_occupied = true;
      } else {
        have_free = true;
        free_mark = value.Mark();
      }
    } else if (key == "mode") {
      const std::string mode = value.IsScalar() ? value.Scalar() : std::string();
      if (mode == "trinary") {
        meta.mode = MapMode::kTrinary;
      } else if (mode == "scale") {
        meta.mode = MapMode::kScale;
      } else if (mode == "raw") {
        meta.mode = MapMode::kRaw;
      } else {
        d::add_problem(problems, d::key_problem(yaml_path, value, key, "expected one of trinary, scale, raw"));
      }
    } else {
      d::add_problem(problems,
                     d::key_problem(yaml_path, key_node, key,
                                    "unknown key; a map file has image, resolution, origin, negate, "
                                    "occupied_thresh, free_thresh and mode"));
    }
  }
  for (const char* required : kRequired)
    if (seen.count(required) == 0)
      d::add_problem(problems, d::key_problem(yaml_path, root, required, "required key is missing"));
  if (have_occupied && have_free && !(meta.free_thresh < meta.occupied_thresh))
    d::add_problem(problems, d::key_problem(yaml_path, free_mark, "free_thresh",
                                            "must be smaller than occupied_thresh (" +
                                                std::to_string(meta.occupied_thresh) + ")"));
  if (!problems.empty()) return Status::invalid(problems);
  return Status::ok();
}

// Reads a PGM image (`P5` binary or `P2` ASCII, maxval <= 255).
inline Status read_pgm(const std::string& path, GrayImage& image) {
  image = GrayImage{};
  {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return Status::invalid(path + ": is a directory, not a PGM image");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::not_found(path + ": cannot open image file (" + std::strerror(errno) + ")");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::invalid(path + ": read error");

  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2')) {
    return Status::invalid(path + ": not a PGM image: expected magic 'P5' (binary) or 'P2' (ASCII), found '" +
                           map_io_detail::printable(data, 2) + "'");
  }
  const bool binary = data[1] == '5';
  map_io_detail::PgmCursor cursor(data);
  cursor.advance(2);
  if (!cursor.at_end()) {
    const char c = cursor.peek();
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '#')
      return Status::invalid(path + ": bad PGM header: expected whitespace after the magic number");
  }
  unsigned header[3] = {0, 0, 0};
  static constexpr const char* kFields[] = {"width", "height", "maxval"};
  for (int i = 0; i < 3; ++i) {
    std::string error;
    if (!cursor.read_number(header[i], error))
      return Status::invalid(path + ": bad PGM header: expected " + kFields[i] + ", " + error);
  }
  const unsigned width = header[0];
  const unsigned height = header[1];
  const unsigned maxval = header[2];
  if (width == 0 || height == 0)
    return Status::invalid(path + ": bad PGM header: width and height must be positive (got " +
                           std::to_string(width) + " x " + std::to_string(height) + ")");
  if (maxval == 0 || maxval > 65535)
    return Status::invalid(path + ": bad PGM header: maxval must be 1..255 (got " + std::to_string(maxval) + ")");
  if (maxval > 255)
    return Status::invalid(path + ": 16-bit PGM (maxval " + std::to_string(maxval) +
                           ") is not supported; maxval must be at most 255");

  const std::uint64_t count = static_cast<std::uint64_t>(width) * height;
  if (count > kMaxMapCells) {
    return Status::invalid(path + ": " + std::to_string(width) + " x " + std::to_string(height) +
                           " pixels is more than a map may have (" + std::to_string(kMaxMapCells) + " cells)");
  }
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster (Netpbm PGM specification).
    if (cursor.at_end())
      return Status::invalid(path + ": truncated pixel data: expected " + std::to_string(count) + " bytes, found 0");
    cursor.advance(1);
    if (cursor.remaining() < count) {
      return Status::invalid(path + ": truncated pixel data: expected " + std::to_string(width) + " x " +
                             std::to_string(height) + " = " + std::to_string(count) + " bytes, found " +
                             std::to_string(cursor.remaining()));
    }
    image.pixels.assign(data.begin() + static_cast<std::ptrdiff_t>(cursor.position()),
                        data.begin() + static_cast<std::ptrdiff_t>(cursor.position() + count));
  } else {
    // Every ASCII value takes at least two bytes (digit and separator): reject before allocating.
    if (count > data.size())
      return Status::invalid(path + ": truncated pixel data: expected " + std::to_string(count) +
                             " values, the file is too short");
    image.pixels.resize(count);
    for (std::uint64_t i = 0; i < count; ++i) {
      unsigned v = 0;
      std::string error;
      if (!cursor.read_number(v, error)) {
        image.pixels.clear();
        if (cursor.at_end())
          return Status::invalid(path + ": truncated pixel data: expected " + std::to_string(count) +
                                 " values, found " + std::to_string(i));
        return Status::invalid(path + ": bad pixel value " + std::to_string(i) + ": " + error);
      }
      if (v > maxval) {
        image.pixels.clear();
        return Status::invalid(path + ": pixel " + std::to_string(i) + " has value " + std::to_string(v) +
                               ", more than maxval " + std::to_string(maxval));
      }
      image.pixels[i] = static_cast<std::uint8_t>(v);
    }
  }
  for (std::size_t i = 0; binary && i < image.pixels.size(); ++i) {
    if (image.pixels[i] > maxval) {
      const unsigned v = image.pixels[i];
      image.pixels.clear();
      return Status::invalid(path + ": pixel " + std::to_string(i) + " has value " + std::to_string(v) +
                             ", more than maxval " + std::to_string(maxval));
    }
  }
  image.width = width;
  image.height = height;
  image.maxval = maxval;
  return Status::ok();
}

// One pixel value -> Nav2 cost, per `meta.mode` (see the header comment for the rules and source).
inline std::uint8_t pixel_to_cost(unsigned value, unsigned maxval, const MapMetadata& meta) {
  const double shade = static_cast<double>(value) / static_cast<double>(maxval);
  if (meta.mode == MapMode::kRaw) return static_cast<std::uint8_t>(std::lround(shade * 255.0));
  const double p = meta.negate ? shade : 1.0 - shade;  // occupancy probability (map_io.cpp)
  if (meta.occupied_thresh < p) return cost::kLethal;
  if (p < meta.free_thresh) return cost::kFree;
  if (meta.mode == MapMode::kTrinary) return cost::kUnknown;
  const double t = (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * cost::kMaxNonObstacle));
}

// The image as a costmap: geometry from `meta`, rows flipped so that grid row 0 is the bottom.
inline Costmap image_to_costmap(const GrayImage& image, const MapMetadata& meta) {
  GridGeometry geometry;
  geometry.size_x = image.width;
  geometry.size_y = image.height;
  geometry.resolution = meta.resolution;
  geometry.origin_x = meta.origin_x;
  geometry.origin_y = meta.origin_y;
  Costmap grid(geometry, cost::kUnknown);
  for (unsigned row = 0; row < image.height; ++row) {
    const unsigned my = image.height - 1 - row;  // image row 0 is the top of the map
    const std::uint8_t* source = image.pixels.data() + static_cast<std::size_t>(row) * image.width;
    for (unsigned mx = 0; mx < image.width; ++mx) grid.set(mx, my, pixel_to_cost(source[mx], image.maxval, meta));
  }
  return grid;
}

// Reads the YAML, then its image. On failure `status` says which file and what is wrong.
inline MapLoadResult load_map(const std::string& yaml_path) {
  MapLoadResult result;
  try {
    result.status = read_map_yaml(yaml_path, result.meta);
    if (!result.status) return result;
    GrayImage image;
    result.status = read_pgm(result.meta.image_path, image);
    if (!result.status) return result;
    result.meta.width = image.width;
    result.meta.height = image.height;
    result.grid = image_to_costmap(image, result.meta);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc: never let it cross the caller's boundary
    result.status = Status::internal(yaml_path + ": cannot load map: " + e.what());
    result.grid = Costmap{};
  }
  return result;
}

}  // namespace hanav::sdk
