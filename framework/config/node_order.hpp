// The order in which a pipeline's nodes are built and run: a topological sort of their inputs.
#pragma once

#include "framework/config/pipeline.hpp"
#include "framework/core/diagnostics.hpp"

namespace hanav::framework {

// Fills spec.order with every node after the nodes it takes as inputs, ties in file order; when the
// inputs form a cycle, adds one diagnostic naming it ("a -> b -> a") instead. Every input must name
// an existing node (checked before). Kahn's algorithm with a min-heap of file positions:
// O((nodes + inputs) log nodes).
void order_nodes(PipelineSpec& spec, Diagnostics& diagnostics);

}  // namespace hanav::framework
