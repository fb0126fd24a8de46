// `icub-twin objects`: the object catalogue (models/objects/catalogue.yaml, plus a user-object
// folder with --objects) — a table of the objects (name, segmentation id, set, category,
// instance, shape, size, mass, friction), or JSON lines with --json, optionally filtered by set,
// category or instance, and a rendered contact sheet with --sheet (every listed object alone,
// from 0.3–0.6 m, as the eyes see it).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "sim/objects/catalogue_sheet.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::cli {
namespace {

struct ObjectsArguments {
  std::string catalogue = sim::ObjectCatalogue::builtin_path();
  std::string objects;  // a user-object folder added to the catalogue
  std::string set;
  std::string category;
  int instance = 0;  // 0: every instance
  bool json = false;
  std::string sheet;
  int tile = 96;
  std::uint64_t variation_seed = 0;
};

// Atomic, so a failure leaves nothing half-written; PNG whatever the file is called.
void write_png(const std::string& path, const cv::Mat& image) {
  try {
    write_image_atomically(path, image, ImageFormat::png, {.png_compression = kPngFastest});
  } catch (const Error& e) {
    throw Error("cannot write the PNG: " + e.message()).file(path).field("--sheet");
  }
}

void run_objects(const ObjectsArguments& args) {
  const sim::ObjectCatalogue catalogue =
      args.objects.empty()
          ? sim::ObjectCatalogue::load(args.catalogue)
          : sim::ObjectCatalogue::load(args.catalogue).with_user_objects(args.objects);
  if (!args.set.empty() && catalogue.in_set(args.set).empty()) {
    std::vector<std::string> sets;
    for (const sim::ObjectSpec& o : catalogue.objects()) {
      if (std::find(sets.begin(), sets.end(), o.set) == sets.end()) sets.push_back(o.set);
    }
    std::string known;
    for (const std::string& set : sets) known += (known.empty() ? "" : ", ") + set;
    throw usage_error("no objects in set '" + args.set + "' (" + known + ")", "--set");
  }
  std::vector<const sim::ObjectSpec*> chosen;
  for (const sim::ObjectSpec& o : catalogue.objects()) {
    if ((args.set.empty() || o.set == args.set) &&
        (args.category.empty() || o.category == args.category) &&
        (args.instance == 0 || o.instance == args.instance))
      chosen.push_back(&o);
  }
  if (chosen.empty() && args.instance != 0)
    throw usage_error("no category has an instance " + std::to_string(args.instance), "--instance");
  if (chosen.empty()) {
    std::string hint;
    for (const std::string& c : sim::close_names(args.category, catalogue.categories()))
      hint += (hint.empty() ? "" : ", ") + c;
    throw usage_error("no objects in category '" + args.category + "'; close: " + hint,
                      "--category");
  }
  for (const sim::ObjectSpec* o : chosen) {
    if (args.json) {
      const nlohmann::json line = {{"name", o->name},
                                   {"id", o->id},
                                   {"set", o->set},
                                   {"category", o->category},
                                   {"instance", o->instance},
                                   {"shape", o->shape},
                                   {"size", {o->size.x(), o->size.y(), o->size.z()}},
                                   {"mass", o->mass},
                                   {"friction", o->friction},
                                   {"pattern", sim::pattern_name(o->texture.pattern)},
                                   {"text", o->texture.text}};
      std::cout << line.dump() << '\n';
    } else {
      std::printf("%-12s %4d  %-15s %-9s %d  %-8s %5.3f x %5.3f x %5.3f m  %5.3f kg  mu %.2f\n",
                  o->name.c_str(), o->id, o->set.c_str(), o->category.c_str(), o->instance,
                  o->shape.c_str(), o->size.x(), o->size.y(), o->size.z(), o->mass, o->friction);
    }
  }
  if (!args.sheet.empty()) {
    spdlog::info("rendering {} objects off-screen", chosen.size());
    sim::CatalogueSheetOptions options;
    options.tile = args.tile;
    options.variation_seed = args.variation_seed;
    const sim::CatalogueSheet sheet = sim::render_catalogue_sheet(chosen, options);
    write_png(args.sheet, sheet.image);
    spdlog::info("wrote the contact sheet to {}", args.sheet);
  }
}

void register_objects_command(CLI::App& app) {
  auto args = std::make_shared<ObjectsArguments>();
  auto* command = app.add_subcommand(
      "objects",
      "List the object catalogue (names, segmentation ids, sizes, masses) and optionally render "
      "a contact sheet of the objects.");
  command->add_option("--catalogue", args->catalogue, "Catalogue file (YAML)")
      ->capture_default_str()
      ->check(input_file());
  command->add_option("--objects", args->objects,
                      "Also a folder of your own objects (docs/objects.md#your-own-objects)");
  command->add_option("--set", args->set,
                      "Only this set: categorization, icubworld1, icwt or user (--objects)");
  command->add_option("--category", args->category, "Only this category (e.g. mug)");
  command->add_option("--instance", args->instance,
                      "Only this instance of each category (e.g. 1: one object per category)");
  command->add_flag("--json", args->json, "One JSON object per line instead of a table");
  command->add_option("--sheet", args->sheet, "Also render the listed objects into this PNG")
      ->check(output_file());
  command->add_option("--tile", args->tile, "Pixels per object view on the sheet")
      ->capture_default_str();
  command
      ->add_option("--variation-seed", args->variation_seed,
                   "A seeded 'acquisition day' look (0 = the catalogue's colours)")
      ->capture_default_str();
  command->callback([args] {
    if (args->tile < 16 || args->tile > 1024) throw usage_error("must lie in [16, 1024]", "--tile");
    if (args->instance < 0) throw usage_error("must be at least 0", "--instance");
    run_objects(*args);
  });
}

const CommandRegistration registration{"objects", register_objects_command};

}  // namespace
}  // namespace icub::cli
