#include "framework/core/diagnostics.hpp"

#include <fmt/format.h>

namespace hanav::framework {

std::string Diagnostic::format() const {
  std::string location = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) location += fmt::format(":{}:{}", where.line, where.column);
  std::string text = fmt::format("{}: error: {}", location, message);
  if (!key.empty()) text += fmt::format(" (key '{}')", key);
  return text;
}

void Diagnostics::add(SourceLocation where, std::string key, std::string message) {
  items_.push_back({std::move(where), std::move(key), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : items_) {
    out += d.format();
    out += '\n';
  }
  return out;
}

}  // namespace hanav::framework
