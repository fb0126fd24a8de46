// PipelineOptions: its option table (the stages' tables, then augment_flip and threads), the
// check and JSON both ways (the model file and the CLI's --json report) from that table.
#include "common/option_table.hpp"
#include "recognition/pipeline.hpp"

namespace icub::recognition {

const OptionTable<PipelineOptions>& PipelineOptions::table() {
  using O = PipelineOptions;
  static const auto table =
      OptionTable<O>()
          .include(&O::sift, DenseSiftOptions::table())
          .include(&O::dictionary, DictionaryOptions::table())
          .include(&O::coder, CoderOptions::table())
          .include(&O::pooling, PoolingOptions::table())
          .include(&O::normalization, NormalizationOptions::table())
          .include(&O::classifier, ClassifierOptions::table())
          .add("augment_flip", &O::augment_flip,
               "Also train on horizontally flipped copies of the images")
          .add("threads", &O::threads, "Worker threads over images (≤ 0: one per core)");
  return table;
}

void PipelineOptions::check() const {
  table().check(*this);
}

nlohmann::json to_json(const PipelineOptions& options) {
  return PipelineOptions::table().to_json(options);
}

PipelineOptions pipeline_options_from_json(const nlohmann::json& json) {
  // Files written before approximate BCE was a coder type of its own say
  // {"type": "bce", "bce_approximate": true}.
  const auto coder = json.is_object() ? json.find("coder") : json.end();
  const auto is = [&](const char* key, const nlohmann::json& value) {
    return coder != json.end() && coder->is_object() && coder->contains(key) &&
           coder->at(key) == value;
  };
  if (is("bce_approximate", true) && is("type", "bce")) {
    nlohmann::json updated = json;
    updated["coder"]["type"] = to_string(CoderType::bce_ann);
    return pipeline_options_from_json(updated);
  }
  PipelineOptions options;
  PipelineOptions::table().from_json(json, options);
  return options;
}

}  // namespace icub::recognition
