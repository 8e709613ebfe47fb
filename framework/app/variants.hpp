// `hanav eval --variant NAME:KEY=VALUE[,KEY=VALUE...]`: named sets of pipeline overrides, each run as
// a pipeline of its own (issue #15: A/B runs of solver backends and parameters).
//
// A variant's keys are pipeline keys, as `--set pipeline.KEY=VALUE` takes them (the `pipeline.`
// prefix is optional). They are applied after `--set`. Values may hold commas ([1, 2]): the body
// is cut only at a comma that starts another `KEY=`.
#pragma once

#include <string>
#include <vector>

#include "framework/config/yaml_file.hpp"
#include "framework/core/diagnostics.hpp"

namespace hanav::framework::app {

struct Variant {
  std::string name;                 // [A-Za-z0-9_.-]+, unique
  std::vector<Override> overrides;  // pipeline keys (no `pipeline.` prefix)
  std::vector<std::string> texts;   // "KEY=VALUE" as given (prefix removed), for the records
};

// Parses every `--variant` argument; false with a diagnostic per problem (bad syntax, empty or
// repeated name, no override).
bool parse_variants(const std::vector<std::string>& arguments, std::vector<Variant>& out, Diagnostics& diagnostics);

}  // namespace hanav::framework::app
