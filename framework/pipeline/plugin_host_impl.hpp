// The host services handed to each plugin instance (hanav::PluginHost).
#pragma once

#include <string>

#include "hanav/plugin.hpp"

namespace hanav::framework {

class PluginHostImpl final : public PluginHost {
 public:
  PluginHostImpl(std::string instance_name, RobotLimits robot)
      : instance_name_(std::move(instance_name)), robot_(robot) {}
  void log(LogLevel level, std::string_view message) override;
  [[nodiscard]] const RobotLimits& robot() const override { return robot_; }
  [[nodiscard]] std::string_view instance_name() const override { return instance_name_; }

 private:
  std::string instance_name_;
  RobotLimits robot_;
};

}  // namespace hanav::framework
