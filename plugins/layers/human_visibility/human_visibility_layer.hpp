// `human_visibility` layer: CoHAN's HumanVisibilityLayer (mission_spec.md §5; [CP]
// `human_layers/src/human_visibility_layer.cpp`).
//
// What it is for: a robot that comes up behind a standing person surprises them. This layer puts
// the human Gaussian (layers/human_common/human_gaussian.hpp) on the half-plane behind each
// standing human only, h · (p_cell − p_h) ≤ 0 with h = (cos θ, sin θ) the human's heading, so the
// planner prefers paths the human can see. Which humans are drawn, how cells are written and the
// bounds are those of layers/human_common/human_gaussian_layer.hpp. A human whose heading is not
// finite is skipped. Defaults: amplitude 254, radius 1.5 m (CoHAN cfg/HumanVLayer.cfg).
#pragma once

#include "hanav/params.hpp"
#include "layers/human_common/human_gaussian_layer.hpp"

namespace hanav::plugins {

class HumanVisibilityLayer final : public layers::HumanGaussianLayer {
 public:
  static constexpr double kDefaultAmplitude = 254.0;
  static ParamSchema schema();

  HumanVisibilityLayer() : HumanGaussianLayer(layers::HumanGaussianRegion::kBehind) {}
};

}  // namespace hanav::plugins
