// Internal to framework/scenario: the parts of the loader that live in their own files (humans,
// crowd, replay) and what expand_humans shares with the loader (which replayed people are chosen).
#pragma once

#include <string>
#include <vector>

#include "framework/scenario/scenario.hpp"
#include "framework/scenario/scenario_fields.hpp"
#include "hanav/sdk/eth_ucy.hpp"

namespace hanav::framework::scenario::detail {

// "known: a, b" or "none are registered", for unknown-model messages.
std::string known_human_models(const PluginRegistry& registry);

// `world.geometry:`. Returns false when the block has problems (`out` holds what could be read).
bool parse_geometry(const YAML::Node& block, const Fields& fields, Geometry& out);

// `humans:` (a list of maps). Appends one Human per valid item and, to `items`, the index of the
// list item it came from (for the map checks); problems go through `fields`.
void parse_humans(const YAML::Node& list, const Fields& fields, const PluginRegistry& registry, std::vector<Human>& out,
                  std::vector<std::size_t>& items);

// `crowd:`. Returns false when the block has problems.
bool parse_crowd(const YAML::Node& block, const Fields& fields, const PluginRegistry& registry, Crowd& out);

// `replay:`, including reading the file (sdk::load_eth_ucy: a malformed row is reported with the
// data file's own line). `persons` is how many people the block selects (for id checks).
bool parse_replay(const YAML::Node& block, const Fields& fields, const PluginRegistry& registry, Replay& out,
                  std::size_t& persons);

// Person ids of the replay, in order of first appearance at or after `start_frame`, at most
// `max_humans` of them (ties in the first frame broken by person id).
std::vector<int> select_replay_persons(const sdk::PedestrianTable& table, const Replay& replay);

// Appends the replayed people as humans with ids first_id, first_id + 1, ... (model `replay`,
// params filled in, start and end times relative to `start_frame`).
Status append_replay_humans(const Replay& replay, int first_id, std::vector<Human>& out);

// The parameter names the `replay` model receives (its schema must declare exactly these).
inline constexpr const char* kReplayParams[] = {"file",        "person_id", "frame_period",
                                                "start_frame", "translate", "rotate"};

// Crowd placement on an already built map (expand_humans without reloading the world).
Status expand_humans_on(const Scenario& scenario, const Costmap& map, std::uint64_t seed, std::vector<Human>& out);

}  // namespace hanav::framework::scenario::detail
