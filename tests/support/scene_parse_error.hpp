// The error a scene text gives when parsed as "scene.yaml" ("" when it parses), for the scene
// reader's tests.
#pragma once

#include <string>

#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::testing {

inline std::string scene_parse_error(const std::string& yaml) {
  try {
    sim::parse_scene_spec(yaml, "scene.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace icub::testing
