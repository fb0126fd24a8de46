// lab_fragment (sim/lab/lab_fragment.hpp): the prop frames, the geom writer, the wall props and
// the ceiling lights; the floor props are in lab_furniture.cpp.
#include "sim/lab/lab_fragment.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "lab/lab_geometry.hpp"
#include "lab/lab_textures.hpp"
#include "model/scene_surfaces.hpp"
#include "sim/lab/lab_photos.hpp"
#include "sim/objects/procedural_mesh.hpp"
#include "sim/objects/procedural_texture.hpp"

namespace icub::sim {
namespace detail {
namespace {

using V = Eigen::Vector3d;

std::string rgba(const V& c) {
  return mjcf_numbers({c.x(), c.y(), c.z(), 1.0});
}

}  // namespace

PropWriter::PropWriter(MjcfFragment& fragment, const std::string& name, const V& origin, double yaw)
    : fragment_(fragment), prefix_("lab_" + name), origin_(origin), yaw_(yaw) {}

PropWriter::~PropWriter() {
  fragment_.worldbody += body_.str();
}

V PropWriter::world(const V& local) const {
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return origin_ + V(c * local.x() - s * local.y(), s * local.x() + c * local.y(), local.z());
}

void PropWriter::box(const V& centre, const V& half, const V& rgb, const std::string& extra) {
  const V p = world(centre);
  body_ << "<geom name=\"" << prefix_ << "_" << count_++ << "\" type=\"box\" pos=\""
        << mjcf_numbers({p.x(), p.y(), p.z()}) << "\" axisangle=\"0 0 1 " << yaw_ << "\" size=\""
        << mjcf_numbers({half.x(), half.y(), half.z()}) << "\" rgba=\"" << rgba(rgb)
        << "\" contype=\"0\" conaffinity=\"0\"" << extra << "/>\n";
}

void PropWriter::cylinder(const V& centre, double radius, double half_height, const V& rgb) {
  const V p = world(centre);
  body_ << "<geom name=\"" << prefix_ << "_" << count_++ << "\" type=\"cylinder\" pos=\""
        << mjcf_numbers({p.x(), p.y(), p.z()}) << "\" size=\""
        << mjcf_numbers({radius, half_height}) << "\" rgba=\"" << rgba(rgb)
        << "\" contype=\"0\" conaffinity=\"0\"/>\n";
}

void PropWriter::panel(const V& centre, const V& size, const cv::Mat& image, double emission) {
  const std::string name = prefix_ + "_panel" + std::to_string(count_);
  fragment_.files.emplace_back(name + ".obj", to_obj(sim::box(size)));
  fragment_.files.emplace_back(name + ".png", encode_png(image));
  std::ostringstream assets;
  assets << "<mesh name=\"" << name << "\" file=\"" << name << ".obj\"/>\n"
         << "<texture name=\"" << name << "\" type=\"2d\" file=\"" << name << ".png\"/>\n"
         << "<material name=\"" << name << "\" texture=\"" << name << "\" rgba=\"1 1 1 1\" "
         << "emission=\"" << emission << "\" specular=\"0.2\" shininess=\"0.5\"/>\n";
  fragment_.assets += assets.str();
  const V p = world(centre);
  body_ << "<geom name=\"" << prefix_ << "_" << count_++ << "\" type=\"mesh\" mesh=\"" << name
        << "\" material=\"" << name << "\" pos=\"" << mjcf_numbers({p.x(), p.y(), p.z()})
        << "\" axisangle=\"0 0 1 " << yaw_ << "\" contype=\"0\" conaffinity=\"0\"/>\n";
}

void PropWriter::light(const V& local, const V& direction, const V& diffuse, bool directional) {
  const V p = world(local);
  const V d = direction.normalized();
  const V specular = 0.3 * diffuse;
  body_ << "<light name=\"" << prefix_ << "_light\" pos=\"" << mjcf_numbers({p.x(), p.y(), p.z()})
        << "\" dir=\"" << mjcf_numbers({d.x(), d.y(), d.z()}) << "\" diffuse=\""
        << mjcf_numbers({diffuse.x(), diffuse.y(), diffuse.z()}) << "\" specular=\""
        << mjcf_numbers({specular.x(), specular.y(), specular.z()}) << "\" directional=\""
        << (directional ? "true" : "false")
        << "\" cutoff=\"75\" exponent=\"2\" castshadow=\"false\"/>\n";
}

namespace {

// The frame of a wall prop: on the wall's inner face, x pointing into the room.
struct WallFrame {
  V origin;
  double yaw;
};
WallFrame wall_frame(const LabProp& prop, const RoomSpec& room, double centre_height) {
  const double e = room.half_extent;
  switch (prop.wall) {
    case LabWall::front:
      return {{e, prop.at, centre_height}, M_PI};
    case LabWall::back:
      return {{-e, prop.at, centre_height}, 0.0};
    case LabWall::left:
      return {{prop.at, e, centre_height}, -M_PI / 2};
    case LabWall::right:
      return {{prop.at, -e, centre_height}, M_PI / 2};
  }
  return {{e, prop.at, centre_height}, M_PI};
}

// The photo cropped to the poster's aspect (width / height), centred.
cv::Mat cover_crop(const cv::Mat& photo, double aspect) {
  cv::Rect crop(0, 0, photo.cols, photo.rows);
  if (photo.cols > aspect * photo.rows) {
    crop.width = std::max(1, static_cast<int>(std::lround(aspect * photo.rows)));
    crop.x = (photo.cols - crop.width) / 2;
  } else {
    crop.height = std::max(1, static_cast<int>(std::lround(photo.cols / aspect)));
    crop.y = (photo.rows - crop.height) / 2;
  }
  return photo(crop).clone();
}

class LabWriter {
 public:
  LabWriter(const LabSpec& lab, const RoomSpec& room, int segments)
      : lab_(lab), room_(room), segments_(segments) {
    if (!lab.photos.empty()) {
      try {
        photos_ = list_lab_photos(lab.photos);
      } catch (Error& e) {
        if (!e.field()) e.field("lab.photos");
        throw;
      }
    }
  }

  LabPart build() {
    if (!lab_.props.empty()) {  // a lab has a ceiling (the plain room is open above the walls)
      const double e = room_.half_extent;
      PropWriter ceiling(part_.fragment, "ceiling", {0, 0, room_.wall_height + 0.01}, 0.0);
      ceiling.box({0, 0, 0}, {e, e, 0.01}, {0.9, 0.9, 0.88});
    }
    for (std::size_t i = 0; i < lab_.props.size(); ++i)
      write(lab_.props[i], "lab.props[" + std::to_string(i) + "]");
    // One static body without collidable geoms: MuJoCo's broad phase skips it, where the same
    // geoms in the world body would be paired with every robot body at every step.
    part_.fragment.worldbody =
        "<body name=\"" + std::string(kLabBody) + "\">\n" + part_.fragment.worldbody + "</body>\n";
    return std::move(part_);
  }

 private:
  void write(const LabProp& prop, const std::string& field) {
    const std::vector<double> s = lab_size(prop);
    switch (placement_of(prop.kind)) {
      case LabPlacement::floor: {
        const double yaw = prop.yaw.value_or(std::atan2(-prop.position.y(), -prop.position.x()));
        const double base = prop.kind == LabPropKind::monitor ? 0.0 : prop.elevation.value_or(0.0);
        PropWriter w(part_.fragment, prop.name, {prop.position.x(), prop.position.y(), base}, yaw);
        if (prop.kind == LabPropKind::desk) write_desk(prop, w);
        if (prop.kind == LabPropKind::monitor) write_monitor(prop, w);
        if (prop.kind == LabPropKind::chair) write_chair(prop, w);
        if (prop.kind == LabPropKind::cabinet) write_cabinet(prop, w);
        if (prop.kind == LabPropKind::shelf)
          write_shelf(prop, w, field, segments_, part_.object_bodies);
        return;
      }
      case LabPlacement::wall: {
        const double centre = prop.height.value_or(prop.kind == LabPropKind::door         ? s[1] / 2
                                                   : prop.kind == LabPropKind::window     ? 1.45
                                                   : prop.kind == LabPropKind::whiteboard ? 1.35
                                                                                          : 1.6);
        const WallFrame frame = wall_frame(prop, room_, centre);
        PropWriter w(part_.fragment, prop.name, frame.origin, frame.yaw);
        write_wall_prop(prop, s[0], s[1], w, field);
        return;
      }
      case LabPlacement::ceiling: {
        PropWriter w(part_.fragment, prop.name,
                     {prop.position.x(), prop.position.y(), room_.wall_height}, 0.0);
        const V colour = prop.on ? V(0.97, 0.97, 1.0) : V(0.7, 0.7, 0.72);
        const std::string material = w.prefix() + "_lit";
        part_.fragment.assets += "<material name=\"" + material + "\" rgba=\"" +
                                 mjcf_numbers({colour.x(), colour.y(), colour.z(), 1.0}) +
                                 "\" emission=\"" + (prop.on ? "1" : "0") + "\"/>\n";
        w.box({0, 0, -0.012}, {s[0] / 2, s[1] / 2, 0.012}, colour,
              " material=\"" + material + "\"");
        const double intensity = prop.intensity < 0.0 ? 0.12 : prop.intensity;
        if (prop.on && intensity > 0.0)
          w.light({0, 0, -0.05}, {0, 0, -1}, intensity * prop.light_colour, false);
        return;
      }
    }
  }

  void write_wall_prop(const LabProp& prop, double width, double height, PropWriter& w,
                       const std::string& field) {
    LookRandom random(prop.seed);
    const V frame_colour = random.tint({0.85, 0.85, 0.84}, 0.08);
    switch (prop.kind) {
      case LabPropKind::poster: {
        const double aspect = width / height;
        cv::Mat image;
        if (photos_.empty()) {
          image = poster_texture(prop.seed, aspect);
        } else {
          const std::size_t index =
              static_cast<std::size_t>(prop.photo >= 0 ? prop.photo : poster_count_) %
              photos_.size();
          try {
            image = cover_crop(load_lab_photo(photos_[index]), aspect);
          } catch (Error& e) {
            if (!e.field()) e.field(field + ".photo");
            throw;
          }
        }
        ++poster_count_;
        w.panel({0.003, 0, 0}, {0.004, width, height}, image, 0.0);
        return;
      }
      case LabPropKind::whiteboard:
        w.box({0.01, 0, 0}, {0.01, width / 2 + 0.02, height / 2 + 0.02}, {0.7, 0.71, 0.73});
        w.panel({0.022, 0, 0}, {0.004, width, height}, whiteboard_texture(prop.seed), 0.1);
        w.box({0.05, 0, -height / 2 - 0.02}, {0.04, width / 3, 0.01}, {0.7, 0.71, 0.73});
        return;
      case LabPropKind::door: {
        const V wood = random.tint({0.55, 0.40, 0.27}, 0.1);
        w.box({0.02, 0, 0}, {0.02, width / 2, height / 2}, wood);
        w.box({0.025, 0, height / 2 + 0.03}, {0.025, width / 2 + 0.05, 0.03}, frame_colour);
        for (double side : {-1.0, 1.0})
          w.box({0.025, side * (width / 2 + 0.025), 0.015}, {0.025, 0.025, height / 2 + 0.015},
                frame_colour);
        w.box({0.06, -width / 2 + 0.1, -0.05}, {0.02, 0.06, 0.01}, {0.7, 0.7, 0.72});
        return;
      }
      case LabPropKind::window: {
        // The view, emissive (brighter than any lit wall), in a frame with a transom.
        w.panel({0.003, 0, 0}, {0.004, width, height}, window_texture(prop.seed), 1.0);
        w.box({0.03, 0, height / 2 + 0.03}, {0.03, width / 2 + 0.06, 0.03}, frame_colour);
        w.box({0.06, 0, -height / 2 - 0.03}, {0.06, width / 2 + 0.06, 0.03}, frame_colour);
        for (double side : {-1.0, 1.0})
          w.box({0.03, side * (width / 2 + 0.03), 0}, {0.03, 0.03, height / 2}, frame_colour);
        w.box({0.02, 0, 0}, {0.02, 0.025, height / 2}, frame_colour);
        const double intensity = prop.intensity < 0.0 ? 0.35 : prop.intensity;
        if (intensity > 0.0) {
          // Daylight comes in through the window, from above: 35° down from the inward normal.
          const V inward = w.world({1, 0, 0}) - w.world({0, 0, 0});
          const V direction =
              prop.light_direction.value_or(V(inward.x() * 0.82, inward.y() * 0.82, -0.57));
          w.light({0.5, 0, 0.3}, direction, intensity * prop.light_colour, true);
        }
        return;
      }
      default:
        return;
    }
  }

  const LabSpec& lab_;
  const RoomSpec& room_;
  int segments_;
  std::vector<std::filesystem::path> photos_;
  int poster_count_ = 0;
  LabPart part_;
};

}  // namespace
}  // namespace detail

LabPart lab_fragment(const LabSpec& lab, const RoomSpec& room, int object_mesh_segments) {
  check_lab(lab, room, "lab");
  return detail::LabWriter(lab, room, object_mesh_segments).build();
}

}  // namespace icub::sim
