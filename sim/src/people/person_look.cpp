// person_look and person_build (sim/model/person_fragment.hpp): a seeded person and the segment
// lengths of their body, in adult proportions of their height.
#include <algorithm>
#include <array>
#include <random>

#include "sim/model/person_fragment.hpp"

namespace icub::sim {
namespace {

std::uint64_t mixed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + stream + 0x5e7a11;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

Colour jittered(const Colour& c, std::mt19937_64& rng, double amount) {
  std::uniform_real_distribution<double> u(-amount, amount);
  auto clamp = [](double v) { return std::clamp(v, 0.0, 1.0); };
  const double shade = u(rng);
  return {clamp(c.r + shade + 0.3 * u(rng)), clamp(c.g + shade + 0.3 * u(rng)),
          clamp(c.b + shade + 0.3 * u(rng))};
}

// A saturated-enough cloth colour of a random hue.
Colour cloth_colour(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double hue = 6.0 * u(rng), saturation = 0.25 + 0.6 * u(rng), value = 0.3 + 0.6 * u(rng);
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - static_cast<int>(hue);
  const double p = value * (1 - saturation), q = value * (1 - saturation * f),
               t = value * (1 - saturation * (1 - f));
  const std::array<Colour, 6> by_sector{Colour{value, t, p}, Colour{q, value, p},
                                        Colour{p, value, t}, Colour{p, q, value},
                                        Colour{t, p, value}, Colour{value, p, q}};
  return by_sector[static_cast<size_t>(sector)];
}

}  // namespace

PersonLook person_look(std::uint64_t seed) {
  std::mt19937_64 rng(mixed(seed, 1));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&rng](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  // Skin tones from light to dark, hair colours from black to grey.
  static const std::array<Colour, 6> skins{Colour{0.94, 0.78, 0.68}, Colour{0.88, 0.68, 0.56},
                                           Colour{0.78, 0.58, 0.44}, Colour{0.64, 0.45, 0.32},
                                           Colour{0.48, 0.32, 0.22}, Colour{0.34, 0.22, 0.15}};
  static const std::array<Colour, 6> hairs{Colour{0.05, 0.04, 0.04}, Colour{0.20, 0.12, 0.07},
                                           Colour{0.40, 0.26, 0.14}, Colour{0.80, 0.66, 0.40},
                                           Colour{0.55, 0.22, 0.08}, Colour{0.62, 0.62, 0.60}};
  static const std::array<Colour, 4> irises{Colour{0.28, 0.17, 0.09}, Colour{0.12, 0.08, 0.05},
                                            Colour{0.25, 0.42, 0.62}, Colour{0.30, 0.45, 0.28}};
  // Plain tops and heather knits: stripes and checks drawn on the body's primitive shapes alias
  // into bold diamonds at the eye cameras' resolution, a pattern no real shirt shows.
  PersonLook look;
  look.skin = jittered(skins[pick(skins.size())], rng, 0.03);
  look.hair = jittered(hairs[pick(hairs.size())], rng, 0.03);
  look.iris = irises[pick(irises.size())];
  look.trousers =
      jittered(u(rng) < 0.5 ? Colour{0.13, 0.17, 0.30} : Colour{0.18, 0.18, 0.18}, rng, 0.06);
  look.shoes = jittered(Colour{0.10, 0.08, 0.07}, rng, 0.05);
  look.shirt.pattern = u(rng) < 0.6 ? Pattern::solid : Pattern::noise;
  look.shirt.base = cloth_colour(rng);
  look.shirt.secondary = u(rng) < 0.5 ? Colour{0.92, 0.92, 0.90} : cloth_colour(rng);
  // A knit's two yarns are close in colour; the draw above stays so the later draws do not shift.
  if (look.shirt.pattern == Pattern::noise)
    look.shirt.secondary = jittered(look.shirt.base, rng, 0.12);
  look.shirt.accent = cloth_colour(rng);
  look.shirt.scale = 24.0 + 16.0 * u(rng);  // a knit's grain, finer than any print
  look.shirt.angle = u(rng) < 0.7 ? 0.0 : 90.0;
  look.shirt.seed = mixed(seed, 2);
  look.shirt.width = look.shirt.height = 256;
  look.short_sleeves = u(rng) < 0.3;
  look.hair_length = u(rng) * u(rng);
  look.height = 1.58 + 0.32 * u(rng);
  look.shoulder_width = std::clamp(0.34 + 0.06 * u(rng) + 0.12 * (look.height - 1.58), 0.32, 0.46);
  return look;
}

PersonBuild person_build(const PersonLook& look) {
  PersonBuild b;
  const double h = look.height;
  b.scale = h / 1.72;
  b.hip_height = 0.52 * h;
  b.hip_half_width = 0.09 * b.scale;
  b.torso_length = 0.29 * h;
  b.shoulder_half_width = look.shoulder_width / 2.0;
  b.neck_length = 0.045 * h;
  b.upper_arm = 0.17 * h;
  b.forearm = 0.15 * h;
  b.leg = b.hip_height - 0.06 * b.scale;
  b.thigh = 0.235 * h;  // the knee joint at 0.285 h, as in adult proportions
  return b;
}

}  // namespace icub::sim
