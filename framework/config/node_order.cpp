#include "framework/config/node_order.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

namespace hanav::framework {
namespace {

void report_cycle(const PipelineSpec& spec, const std::set<std::string>& done, Diagnostics& diagnostics) {
  std::map<std::string, const NodeSpec*> by_id;
  for (const auto& n : spec.nodes) by_id[n.id] = &n;
  // Walk inputs from any unfinished node until a node repeats: that is a cycle.
  const NodeSpec* start = nullptr;
  for (const auto& n : spec.nodes)
    if (!done.count(n.id)) { start = &n; break; }
  std::vector<std::string> walk;
  std::set<std::string> walked;
  const NodeSpec* cur = start;
  while (walked.insert(cur->id).second) {
    walk.push_back(cur->id);
    for (const auto& in : cur->inputs) {
      if (!done.count(in.second)) {
        cur = by_id.at(in.second);
        break;
      }
    }
  }
  const auto begin = std::find(walk.begin(), walk.end(), cur->id);
  std::vector<std::string> cycle(begin, walk.end());
  cycle.push_back(cur->id);
  std::reverse(cycle.begin(), cycle.end());
  diagnostics.add(cur->where, "nodes." + cur->id + ".inputs",
                   fmt::format("the node inputs form a cycle: {}", fmt::join(cycle, " -> ")));
}

}  // namespace

void order_nodes(PipelineSpec& spec, Diagnostics& diagnostics) {
  const std::size_t count = spec.nodes.size();
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < count; ++i) position[spec.nodes[i].id] = i;
  std::vector<int> pending(count, 0);                 // inputs not yet ordered
  std::vector<std::vector<std::size_t>> users(count);  // the nodes that take each node as an input
  for (std::size_t i = 0; i < count; ++i) {
    for (const auto& in : spec.nodes[i].inputs) {
      ++pending[i];
      users[position.at(in.second)].push_back(i);
    }
  }
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t i = 0; i < count; ++i)
    if (pending[i] == 0) ready.push(i);
  std::set<std::string> done;
  while (!ready.empty()) {
    const std::size_t next = ready.top();
    ready.pop();
    done.insert(spec.nodes[next].id);
    spec.order.push_back(spec.nodes[next].id);
    for (std::size_t user : users[next])
      if (--pending[user] == 0) ready.push(user);
  }
  if (done.size() < count) report_cycle(spec, done, diagnostics);
}

}  // namespace hanav::framework
