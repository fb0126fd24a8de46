// person_fragment and add_people (sim/model/person_fragment.hpp): the MJCF of a person, one mocap
// body per segment, built from primitive geoms (ellipsoids, capsules, spheres, boxes).
#include "sim/model/person_fragment.hpp"

#include <optional>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "model/scene_surfaces.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

using detail::mjcf_numbers;

// Where a person's bodies wait until they are first posed: far below the floor.
const char* const kParked = "0 0 -20";

// Geoms of one body, every one contact-free and visible (group 1).
class Geoms {
 public:
  Geoms(std::string prefix, double scale) : prefix_(std::move(prefix)), s_(scale) {}
  void capsule(const std::string& material, double radius, const Eigen::Vector3d& a,
               const Eigen::Vector3d& b) {
    open("capsule", material) << "size=\"" << s_ * radius << "\" fromto=\""
                              << mjcf_numbers({s_ * a.x(), s_ * a.y(), s_ * a.z(), s_ * b.x(),
                                               s_ * b.y(), s_ * b.z()})
                              << "\"/>\n";
  }
  void ellipsoid(const std::string& material, const Eigen::Vector3d& half,
                 const Eigen::Vector3d& at) {
    open("ellipsoid", material) << "size=\""
                                << mjcf_numbers({s_ * half.x(), s_ * half.y(), s_ * half.z()})
                                << "\" pos=\"" << position(at) << "\"/>\n";
  }
  void sphere(const std::string& material, double radius, const Eigen::Vector3d& at) {
    open("sphere", material) << "size=\"" << s_ * radius << "\" pos=\"" << position(at) << "\"/>\n";
  }
  void box(const std::string& material, const Eigen::Vector3d& half, const Eigen::Vector3d& at) {
    open("box", material) << "size=\""
                          << mjcf_numbers({s_ * half.x(), s_ * half.y(), s_ * half.z()})
                          << "\" pos=\"" << position(at) << "\"/>\n";
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream& open(const char* type, const std::string& material) {
    out_ << "    <geom type=\"" << type << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" "
         << "material=\"" << prefix_ << "_" << material << "\" ";
    return out_;
  }
  std::string position(const Eigen::Vector3d& p) const {
    return mjcf_numbers({s_ * p.x(), s_ * p.y(), s_ * p.z()});
  }
  std::string prefix_;
  double s_;
  std::ostringstream out_;
};

std::string body(const std::string& name, const std::string& geoms, const Pose* at) {
  std::string place = std::string("pos=\"") + kParked + "\"";
  if (at) {
    const Eigen::Vector3d& p = at->position;
    const Eigen::Quaterniond q = at->rotation.normalized();
    place = "pos=\"" + mjcf_numbers({p.x(), p.y(), p.z()}) + "\" quat=\"" +
            mjcf_numbers({q.w(), q.x(), q.y(), q.z()}) + "\"";
  }
  return "  <body name=\"" + name + "\" mocap=\"true\" " + place + ">\n" + geoms + "  </body>\n";
}

std::string rgba(const Colour& c) {
  return mjcf_numbers({c.r, c.g, c.b, 1.0});
}

// Torso: pelvis, chest, shoulders and neck. Lengths in metres of a 1.72 m person, except the
// torso's own height and width, which come from the build.
std::string torso_geoms(const std::string& p, const PersonBuild& b) {
  const double s = b.scale;
  Geoms g(p, 1.0);
  const double top = b.torso_length, w = b.shoulder_half_width;
  g.ellipsoid("trousers", {0.11 * s, b.hip_half_width + 0.06 * s, 0.1 * s}, {0, 0, 0.02 * s});
  g.ellipsoid("shirt", {0.09 * s, 0.76 * w, 0.34 * top}, {0, 0, 0.32 * top});
  g.ellipsoid("shirt", {0.088 * s, 0.8 * w + 0.02 * s, 0.3 * top}, {0, 0, 0.7 * top});
  g.capsule("shirt", 0.055 * s, {0, -w + 0.04 * s, top - 0.035 * s},
            {0, w - 0.04 * s, top - 0.035 * s});
  g.capsule("skin", 0.045 * s, {0.005 * s, 0, top - 0.04 * s}, {0.01 * s, 0, top + b.neck_length});
  return g.str();
}

// Head (origin at the top of the neck): skull, face and hair.
std::string head_geoms(const std::string& p, const PersonLook& look, const PersonBuild& b) {
  Geoms g(p, b.scale);
  g.ellipsoid("skin", {0.095, 0.078, 0.115}, {0.01, 0, 0.125});
  for (double side : {-1.0, 1.0}) {
    g.ellipsoid("eye_white", {0.012, 0.014, 0.009}, {0.085, side * 0.032, 0.135});
    g.sphere("iris", 0.0068, {0.092, side * 0.032, 0.135});
    g.capsule("hair", 0.0045, {0.094, side * 0.017, 0.156}, {0.088, side * 0.052, 0.154});
  }
  g.ellipsoid("skin_shade", {0.016, 0.011, 0.024}, {0.1, 0, 0.11});
  g.capsule("lips", 0.0055, {0.092, -0.02, 0.073}, {0.092, 0.02, 0.073});
  // Hair: a cap over the top and back of the skull (the forehead and face stay bare), and for
  // longer hair a fall down the back of the head to the shoulders.
  g.ellipsoid("hair", {0.1, 0.088, 0.1}, {-0.005, 0, 0.165});
  if (look.hair_length > 0.25) {
    const double fall = 0.05 + 0.13 * look.hair_length;
    g.ellipsoid("hair", {0.05, 0.082, fall}, {-0.055, 0, 0.15 - 0.7 * fall});
  }
  return g.str();
}

// An upper arm or forearm hanging along −z from its joint; the forearm ends in a hand (palm and
// closed fingers as one lump) unless `hand` is false.
std::string arm_geoms(const std::string& p, const PersonLook& look, double length, double radius,
                      bool forearm, bool hand, double scale) {
  Geoms g(p, scale);
  const double l = length / scale;
  const bool bare = forearm && look.short_sleeves;
  g.capsule(bare ? "skin" : "shirt", radius, {0, 0, 0}, {0, 0, -l});
  if (forearm && hand) {
    g.ellipsoid("skin", {0.028, 0.02, 0.05}, {0.005, 0, -l - 0.055});
  }
  return g.str();
}

// The thigh from the hip joint and the shank from the knee, both along −z; straight, the two
// capsules make the one trouser leg from hip to ankle.
std::string thigh_geoms(const std::string& p, const PersonBuild& b) {
  Geoms g(p, b.scale);
  g.capsule("trousers", 0.062, {0, 0, -0.02}, {0, 0, -b.thigh / b.scale});
  return g.str();
}

std::string shank_geoms(const std::string& p, const PersonBuild& b) {
  Geoms g(p, b.scale);
  const double l = (b.leg - b.thigh) / b.scale;
  g.capsule("trousers", 0.062, {0, 0, 0}, {0, 0, -l + 0.03});
  g.box("shoes", {0.125, 0.048, 0.035}, {0.045, 0, -l - 0.025});
  return g.str();
}

}  // namespace

PersonBodies person_bodies(const std::string& prefix) {
  PersonBodies b;
  b.torso = prefix + "_torso";
  b.head = prefix + "_head";
  const char* side[2] = {"_r", "_l"};
  for (int k = 0; k < 2; ++k) {
    b.upper_arm[k] = prefix + side[k] + "_upper_arm";
    b.forearm[k] = prefix + side[k] + "_forearm";
    b.leg[k] = prefix + side[k] + "_leg";
    b.shank[k] = prefix + side[k] + "_shank";
  }
  return b;
}

MjcfFragment person_fragment(const std::string& prefix, const PersonLook& look, bool right_hand,
                             const std::optional<PersonPose>& initial) {
  if (prefix.empty() || prefix.find_first_of("\"<>&' ") != std::string::npos)
    throw usage_error("a person's name must be a non-empty XML-safe name", "person.name");
  look.shirt.check();
  const PersonBuild b = person_build(look);
  const PersonBodies bodies = person_bodies(prefix);
  MjcfFragment f;
  const std::string texture = prefix + "_shirt.png";
  f.files.emplace_back(texture, encode_png(make_texture(look.shirt)));
  const Colour shade{0.9 * look.skin.r, 0.85 * look.skin.g, 0.85 * look.skin.b};
  const Colour lips{0.8 * look.skin.r + 0.1, 0.55 * look.skin.g, 0.55 * look.skin.b};
  std::ostringstream a;
  a << "  <texture name=\"" << prefix << "_shirt\" type=\"2d\" file=\"" << texture << "\"/>\n"
    << "  <material name=\"" << prefix << "_shirt\" texture=\"" << prefix
    << "_shirt\" texrepeat=\"1.5 1.5\" rgba=\"1 1 1 1\" specular=\"0.05\"/>\n";
  const std::pair<const char*, Colour> plain[] = {
      {"skin", look.skin},         {"skin_shade", shade}, {"lips", lips},
      {"hair", look.hair},         {"iris", look.iris},   {"eye_white", {0.93, 0.93, 0.9}},
      {"trousers", look.trousers}, {"shoes", look.shoes}};
  for (const auto& [name, colour] : plain) {
    a << "  <material name=\"" << prefix << "_" << name << "\" rgba=\"" << rgba(colour)
      << "\" specular=\"0.1\"/>\n";
  }
  f.assets = a.str();
  const PersonPose* at = initial ? &*initial : nullptr;
  std::string w = body(bodies.torso, torso_geoms(prefix, b), at ? &at->torso : nullptr) +
                  body(bodies.head, head_geoms(prefix, look, b), at ? &at->head : nullptr);
  for (int k = 0; k < 2; ++k) {
    w += body(bodies.upper_arm[k],
              arm_geoms(prefix, look, b.upper_arm, 0.045, false, false, b.scale),
              at ? &at->upper_arm[k] : nullptr);
    w += body(bodies.forearm[k],
              arm_geoms(prefix, look, b.forearm, 0.036, true, k == 1 || right_hand, b.scale),
              at ? &at->forearm[k] : nullptr);
    w += body(bodies.leg[k], thigh_geoms(prefix, b), at ? &at->leg[k] : nullptr);
    w += body(bodies.shank[k], shank_geoms(prefix, b), at ? &at->shank[k] : nullptr);
  }
  f.worldbody = w;
  return f;
}

void add_people(BuiltScene& scene, const std::vector<PersonSpec>& people) {
  std::set<std::string> names;
  for (size_t k = 0; k < people.size(); ++k) {
    const PersonSpec& person = people[k];
    const std::string field = "people[" + std::to_string(k) + "]";
    if (!names.insert(person.name).second)
      throw usage_error("two people are named '" + person.name + "'", field + ".name");
    if (!(person.speed > 0.0)) throw usage_error("must be positive", field + ".speed");
    const std::string prefix = "person_" + person.name;
    const PersonLook look = person_look(person.look_seed);
    try {
      scene.fragment.append(person_fragment(prefix, look, true, bystander_pose(person, 0.0)));
    } catch (Error& e) {
      throw e.field(field + ".name");
    }
    const PersonBodies bodies = person_bodies(prefix);
    for (const std::string* b : {&bodies.torso, &bodies.head}) {
      scene.labels.push_back({*b, segmentation_id::room});
    }
    for (int s = 0; s < 2; ++s) {
      for (const std::string* b :
           {&bodies.upper_arm[s], &bodies.forearm[s], &bodies.leg[s], &bodies.shank[s]}) {
        scene.labels.push_back({*b, segmentation_id::room});
      }
    }
  }
}

}  // namespace icub::sim
