// `generate --preset hello-icubworld --objects DIR --categories crate` with the real twin: the
// dataset shows the user's objects (one folder per object, human and robot mode, train and
// test), the true boxes come from their segmentation ids, generator.json records the folder by
// its content, and another folder content is refused on --resume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"
#include "datasets/dataset_verification.hpp"
#include "support/user_object_files.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using icub::testing::write_text;

TEST(UserObjectsDataset, HelloIcubworldOfUserCategories) {
  const fs::path base =
      fs::temp_directory_path() / ("icub_twin_user_dataset_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const fs::path objects = base / "objects", root = base / "dataset";
  fs::create_directories(objects);
  write_text(objects / "crate.obj", icub::testing::box_obj({0, 0, 0}, {60, 90, 50}));
  icub::testing::write_png(objects / "crate.png", {30, 40, 210});
  write_text(objects / "crate.yaml",
             "mesh: crate.obj\ntexture: crate.png\ncategory: crate\nmass: 0.2\nscale: 0.001\n"
             "up_axis: +y\n");
  write_text(objects / "tall_crate.yaml",
             "mesh: crate.obj\ncategory: crate\nmass: 0.2\nscale: [0.0008, 0.0012, 0.0008]\n"
             "up_axis: +y\ncolour: \"#20c040\"\n");

  GeneratorOptions options;
  options.preset = DatasetPreset::hello_icubworld;
  options.out = root;
  options.objects = objects;
  options.categories = "crate";
  options.frames = 12;
  options.width = 160;
  options.height = 120;
  options.jobs = 2;
  options.worker_command = {ICUB_TWIN_CLI, "--quiet", "generator-worker"};  // one GL per process
  const DatasetPlan plan = plan_dataset(options);
  ASSERT_EQ(plan.sequences.size(), 8u);  // 2 objects × {human, robot} × {train, test}
  std::set<std::string> shown;
  for (const PlannedSequence& s : plan.sequences) shown.insert(s.object);
  EXPECT_EQ(shown, (std::set<std::string>{"crate", "tall_crate"}));

  const GeneratorResult result = generate_dataset(options, exploration_session_factory());
  EXPECT_EQ(result.summary.sequences_missing.size(), 0u);
  for (const char* folder : {"frames/human/train/crate", "frames/robot/test/tall_crate"}) {
    SCOPED_TRACE(folder);
    ASSERT_TRUE(fs::is_directory(root / folder));
    EXPECT_GT(std::distance(fs::directory_iterator(root / folder), fs::directory_iterator()), 10);
  }
  int boxed = 0, records = 0;
  for (const ManifestRecord& r : read_manifest(result.manifest)) {
    ++records;
    if (r.box_true && r.visible_fraction > 0.5) ++boxed;  // the object's own id is in view
  }
  EXPECT_EQ(records, 8 * 12);
  EXPECT_GT(boxed, records / 2);
  EXPECT_TRUE(verify_dataset(root, FileCheck::checksum).ok());

  const nlohmann::json identity = nlohmann::json::parse(std::ifstream(root / "generator.json"));
  EXPECT_EQ(identity.at("objects").at("path"), objects.string());
  EXPECT_EQ(identity.at("objects").at("fnv1a64").get<std::string>().size(), 16u);
  // Changed objects: the dataset is no longer what the folder makes.
  write_text(objects / "crate.yaml",
             "mesh: crate.obj\ntexture: crate.png\ncategory: crate\nmass: 0.25\nscale: 0.001\n"
             "up_axis: +y\n");
  options.resume = true;
  EXPECT_THROW(generate_dataset(options, exploration_session_factory()), Error);

  // Categories that are not the user objects' are usage errors naming them.
  GeneratorOptions bad = options;
  bad.categories = "crates";
  try {
    plan_dataset(bad);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a category of the user objects (crate)"),
              std::string::npos)
        << e.what();
  }
  bad.objects.clear();
  bad.categories = "crate";
  EXPECT_THROW(plan_dataset(bad), Error);
  fs::remove_all(base);
}

}  // namespace
}  // namespace icub::datasets
