// `human_safety` layer: CoHAN's StaticHumanLayer, the paper's "Human Safety" layer
// (mission_spec.md §5; [CP] `human_layers/src/static_human_layer.cpp`).
//
// What it is for: a standing human gets no band in the planner (only moving humans are planned
// jointly); this layer puts a cost disc around each one instead, so the robot's paths keep away
// from people who stand still. The cost is A / max(d, 1) · exp(−d² / (2·var)) at distance d, cut off
// at ≈ 1.254 m for radius 1.5 (layers/human_common/human_gaussian.hpp); which humans are drawn, how
// cells are written and the bounds are those of layers/human_common/human_gaussian_layer.hpp.
// Defaults: amplitude 150, radius 1.5 m (CoHAN cfg/HumanLayer.cfg).
#pragma once

#include "hanav/params.hpp"
#include "layers/human_common/human_gaussian_layer.hpp"

namespace hanav::plugins {

class HumanSafetyLayer final : public layers::HumanGaussianLayer {
 public:
  static constexpr double kDefaultAmplitude = 150.0;
  static ParamSchema schema();

  HumanSafetyLayer() : HumanGaussianLayer(layers::HumanGaussianRegion::kAround) {}
};

}  // namespace hanav::plugins
