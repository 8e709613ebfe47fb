// Configuration problems, collected and reported together (error tier 2, HOUSE_STYLE.md §4).
//
// Every problem names where it comes from: file, line and column (1-based; 0 when unknown, e.g. a
// value given with --set), and the offending key or plugin.
#pragma once

#include <string>
#include <vector>

namespace hanav::framework {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based, 0 = unknown
  int column = 0;  // 1-based, 0 = unknown
};

struct Diagnostic {
  SourceLocation where;
  std::string key;      // dotted key path, e.g. nodes.local_planner.params.dt_ref
  std::string message;
  [[nodiscard]] std::string format() const;  // "file:line:col: error: message (key 'k')"
};

class Diagnostics {
 public:
  void add(SourceLocation where, std::string key, std::string message);
  void append(const Diagnostics& other);
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] std::string format() const;  // one line per problem

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace hanav::framework
