#include "human_safety_layer.hpp"

namespace hanav::plugins {

ParamSchema HumanSafetyLayer::schema() { return HumanGaussianLayer::schema(kDefaultAmplitude); }

}  // namespace hanav::plugins
