// A recognizer as a C++ plugin: a shared library the twin loads (`recognizer: {plugin: lib.so}`
// in a scenario file, `--recognizer-plugin lib.so` on run and demo), for recognizers too fast for
// a process boundary. The library implements scenarios::Recognizer (recognizer.hpp) and exports
//
//   ICUB_TWIN_RECOGNIZER_PLUGIN(MyRecognizer)
//
// which defines the two C functions the twin looks up: the ABI version it was built against, and
// a factory that takes the scenario's pipeline settings as JSON text. The object is destroyed
// before the library is unloaded. Build the plugin with the same compiler and headers as the twin
// (examples/recognizers/plugin/ is built by the project).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/recognizer.hpp"

namespace icub::scenarios {

// Changes whenever Recognizer or the structs it returns change layout.
inline constexpr int kRecognizerPluginAbi = 1;

// Loads the plugin at `path` and creates its recognizer. icub::Error naming the file when it
// cannot be loaded, lacks the functions, was built for another ABI or its factory fails.
std::unique_ptr<Recognizer> load_recognizer_plugin(const std::string& path,
                                                   const nlohmann::json& settings);

}  // namespace icub::scenarios

#define ICUB_TWIN_RECOGNIZER_PLUGIN(Type)                                                       \
  extern "C" int icub_twin_recognizer_plugin_abi() {                                            \
    return ::icub::scenarios::kRecognizerPluginAbi;                                             \
  }                                                                                             \
  extern "C" ::icub::scenarios::Recognizer* icub_twin_create_recognizer(const char* settings) { \
    return new Type(nlohmann::json::parse(settings));                                           \
  }
