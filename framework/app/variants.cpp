#include "framework/app/variants.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace hanav::framework::app {

namespace {

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-' || c == '.';
  });
}

// True when `text` at `pos` starts "IDENT=" with IDENT a dotted key.
bool starts_key(const std::string& text, std::size_t pos) {
  std::size_t i = pos;
  while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) != 0 || text[i] == '_' || text[i] == '.')) ++i;
  return i > pos && i < text.size() && text[i] == '=';
}

}  // namespace

bool parse_variants(const std::vector<std::string>& arguments, std::vector<Variant>& out, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  const SourceLocation where{"--variant", 0, 0};
  for (const std::string& argument : arguments) {
    const std::size_t colon = argument.find(':');
    if (colon == std::string::npos) {
      diagnostics.add(where, argument, "expected NAME:KEY=VALUE[,KEY=VALUE...]");
      continue;
    }
    Variant v;
    v.name = argument.substr(0, colon);
    if (!valid_name(v.name)) {
      diagnostics.add(where, argument, fmt::format("variant name '{}' must be letters, digits, '_', '-' or '.'", v.name));
      continue;
    }
    if (std::any_of(out.begin(), out.end(), [&](const Variant& o) { return o.name == v.name; })) {
      diagnostics.add(where, argument, fmt::format("two variants are named '{}'", v.name));
      continue;
    }
    const std::string body = argument.substr(colon + 1);
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= body.size(); ++i) {
      if (i == body.size() || (body[i] == ',' && starts_key(body, i + 1))) {
        parts.push_back(body.substr(start, i - start));
        start = i + 1;
      }
    }
    bool ok = true;
    for (std::string& part : parts) {
      constexpr std::string_view kPrefix = "pipeline.";
      if (part.rfind(kPrefix, 0) == 0) part = part.substr(kPrefix.size());
      Override o;
      if (part.empty() || !parse_override(part, o, diagnostics)) {
        if (part.empty()) diagnostics.add(where, argument, fmt::format("variant '{}' has an empty KEY=VALUE", v.name));
        ok = false;
        continue;
      }
      o.origin = "--variant " + v.name;
      v.overrides.push_back(std::move(o));
      v.texts.push_back(part);
    }
    if (ok) out.push_back(std::move(v));
  }
  return diagnostics.size() == before;
}

}  // namespace hanav::framework::app
