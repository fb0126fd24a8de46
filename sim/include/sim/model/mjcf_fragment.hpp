// MjcfFragment — a piece of an MJCF document, by section, plus the files it refers to.
//
// MuJoCo 2.2 has no model-editing API (it came with 3.x), so the twin composes MJCF text: the robot
// generator, the object catalogue and the scene builder each produce a fragment, and
// `compose_document` splices them into one <mujoco> document whose files are compiled from
// memory (VirtualFiles). Element names must be unique across fragments: each producer prefixes
// or namespaces its names (robot: the URDF link/joint names; objects: "obj_<name>_...").
//
//   MjcfFragment scene = robot_fragment;
//   scene.append(object_fragment);
//   std::string xml = compose_document(scene, "<option timestep='0.002'/>");
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace icub::sim {

struct MjcfFragment {
  std::string assets;      // children of <asset> (meshes, textures, materials)
  std::string defaults;    // children of the top <default> (named <default class=...> only)
  std::string worldbody;   // children of <worldbody> (bodies, geoms, lights, cameras)
  std::string actuators;   // children of <actuator>
  std::string contacts;    // children of <contact> (pair / exclude)
  std::string equalities;  // children of <equality> (welds, joint couplings)
  std::string tendons;     // children of <tendon>
  std::string sensors;     // children of <sensor>
  // Files referenced by the fragment (mesh OBJ/STL, PNG textures), added to the VFS by name.
  std::vector<std::pair<std::string, std::string>> files;

  void append(const MjcfFragment& other);
};

// A whole <mujoco model="name"> document: `header` is inserted verbatim after the opening tag
// (compiler, option, visual, size elements), then the fragment's sections in MuJoCo's order.
std::string compose_document(const MjcfFragment& fragment, const std::string& model_name,
                             const std::string& header);

}  // namespace icub::sim
