// Reading the `road:` and `metrics:` sections of a scenario file (scenario.cpp calls these).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "vsim/files/yaml_reader.hpp"
#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {

void read_road_section(const files::YamlReader<ScenarioError>& r, const YAML::Node& n,
                       const std::filesystem::path& base_dir, RoadSpec& spec);
void read_metrics_section(const files::YamlReader<ScenarioError>& r, const YAML::Node& n,
                          MetricsSpec& spec);

}  // namespace vsim::scenarios
