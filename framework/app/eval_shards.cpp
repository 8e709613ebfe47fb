// Shards of an evaluation (eval_shards.hpp).
#include "framework/app/eval_shards.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "framework/eval/log_io.hpp"

namespace hanav::framework::app {

namespace fs = std::filesystem;
using Json = nlohmann::json;

bool parse_shard(const std::string& text, ShardSpec& out, std::string& error) {
  const std::size_t slash = text.find('/');
  const auto whole = [](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  ShardSpec s;
  if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), s.index) ||
      !whole(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.count > 100000 || s.index < 1 ||
      s.index > s.count) {
    error = fmt::format("--shard: expected K/N with 1 <= K <= N <= 100000 (e.g. 3/8), got '{}'", text);
    return false;
  }
  out = s;
  return true;
}

std::vector<int> assign_shards(const std::vector<double>& costs, int shards) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(std::max(shards, 1)), 0.0);
  std::vector<int> shard(costs.size(), 0);
  for (const std::size_t job : order) {
    const auto least = std::min_element(load.begin(), load.end());  // the first of equal loads
    shard[job] = static_cast<int>(least - load.begin());
    *least += costs[job];
  }
  return shard;
}

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a (Fowler, Noll, Vo), 64-bit offset basis and prime
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string manifest_name(int shard, int shards) { return fmt::format("shard_{}_of_{}.json", shard, shards); }

std::string manifest_json(const ShardManifest& m) {
  Json j;
  j["format"] = "hanav-eval-shard";
  j["version"] = 1;
  j["hanav_version"] = m.hanav_version;
  j["eval_id"] = m.eval_id;
  j["shard"] = m.shard;
  j["shards"] = m.shards;
  j["total_runs"] = m.total_runs;
  j["inputs"] = Json::array();
  for (const ManifestInput& i : m.inputs) j["inputs"].push_back({{"what", i.what}, {"name", i.name}, {"hash", i.hash}});
  j["arguments"] = m.arguments;
  j["plugins"] = m.plugins;
  j["runs"] = Json::array();
  for (std::size_t r = 0; r < m.runs.size(); ++r)
    j["runs"].push_back({{"job", m.runs[r].job}, {"folder", m.runs[r].folder}, {"seed", r < m.seeds.size() ? m.seeds[r] : 0}});
  j["humans_markdown"] = m.humans_markdown;
  return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

Status parse_manifest(const std::string& text, ShardManifest& out) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Status::invalid("not a JSON object (truncated?)");
  try {
    if (j.at("format") != "hanav-eval-shard" || j.at("version") != 1) return Status::invalid("not a hanav shard manifest of version 1");
    ShardManifest m;
    m.hanav_version = j.at("hanav_version").get<std::string>();
    m.eval_id = j.at("eval_id").get<std::string>();
    m.shard = j.at("shard").get<int>();
    m.shards = j.at("shards").get<int>();
    m.total_runs = j.at("total_runs").get<std::size_t>();
    for (const Json& i : j.at("inputs"))
      m.inputs.push_back({i.at("what").get<std::string>(), i.at("name").get<std::string>(), i.at("hash").get<std::string>()});
    m.arguments = j.at("arguments").get<std::vector<std::string>>();
    m.plugins = j.at("plugins").get<std::vector<std::string>>();
    for (const Json& r : j.at("runs")) {
      m.runs.push_back({r.at("job").get<std::size_t>(), r.at("folder").get<std::string>()});
      m.seeds.push_back(r.at("seed").get<std::uint64_t>());
    }
    m.humans_markdown = j.at("humans_markdown").get<std::string>();
    out = std::move(m);
  } catch (const std::exception& e) {
    return Status::invalid(fmt::format("a key is missing or has the wrong type ({})", e.what()));
  }
  return Status::ok();
}

Status read_manifests(const fs::path& dir, std::vector<ShardManifest>& out, std::vector<fs::path>& files) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("shard_") && name.find("_of_") != std::string::npos && name.ends_with(".json")) found.push_back(e.path());
  }
  if (ec) return Status::invalid(fmt::format("{}: cannot read the folder: {}", dir.string(), ec.message()));
  std::sort(found.begin(), found.end());
  for (const fs::path& f : found) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ShardManifest m;
    if (Status s = parse_manifest(text.str(), m); !s) return Status::invalid(fmt::format("{}: {}", f.string(), s.message()));
    out.push_back(std::move(m));
    files.push_back(f);
  }
  return Status::ok();
}

Status link_run_folder(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove_all(to, ec);
  fs::create_directories(to, ec);
  if (ec) return Status::invalid(fmt::format("{}: cannot create the folder: {}", to.string(), ec.message()));
  for (const auto& e : fs::directory_iterator(from, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const fs::path target = to / e.path().filename();
    fs::create_hard_link(e.path(), target, ec);
    if (ec) {  // another file system: copy
      ec.clear();
      fs::copy_file(e.path(), target, fs::copy_options::overwrite_existing, ec);
    }
    if (ec) return Status::invalid(fmt::format("{}: cannot copy it to {}: {}", e.path().string(), to.string(), ec.message()));
  }
  if (ec) return Status::invalid(fmt::format("{}: cannot read the folder: {}", from.string(), ec.message()));
  return Status::ok();
}

}  // namespace hanav::framework::app
