#include "sim/model/mjcf_fragment.hpp"

#include <sstream>

namespace icub::sim {

void MjcfFragment::append(const MjcfFragment& other) {
  assets += other.assets;
  defaults += other.defaults;
  worldbody += other.worldbody;
  actuators += other.actuators;
  contacts += other.contacts;
  equalities += other.equalities;
  tendons += other.tendons;
  sensors += other.sensors;
  files.insert(files.end(), other.files.begin(), other.files.end());
}

std::string compose_document(const MjcfFragment& fragment, const std::string& model_name,
                             const std::string& header) {
  std::ostringstream xml;
  xml << "<mujoco model=\"" << model_name << "\">\n" << header << '\n';
  auto section = [&xml](const char* tag, const std::string& body) {
    if (!body.empty()) xml << '<' << tag << ">\n" << body << "</" << tag << ">\n";
  };
  section("default", fragment.defaults);
  section("asset", fragment.assets);
  section("worldbody", fragment.worldbody);
  section("tendon", fragment.tendons);
  section("equality", fragment.equalities);
  section("contact", fragment.contacts);
  section("actuator", fragment.actuators);
  section("sensor", fragment.sensors);
  xml << "</mujoco>\n";
  return xml.str();
}

}  // namespace icub::sim
