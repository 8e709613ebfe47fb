#include "human_visibility_layer.hpp"

namespace hanav::plugins {

ParamSchema HumanVisibilityLayer::schema() { return HumanGaussianLayer::schema(kDefaultAmplitude); }

}  // namespace hanav::plugins
