// The stability mode of the scenario runner (scenarios/scenario_runner.hpp): the paper's coder
// comparison (§3.2, Fig. 5) on twin frames. Human-mode sessions show the listed objects; one
// dictionary is learned on all their crops; then, per coder,
//   shift.<coder>.{msd,normalized_msd,support_overlap}        the grid moved by `shift` px on the
//                                                             same crop (Fig. 5's protocol)
//   consecutive.<coder>.{msd,normalized_msd,support_overlap}  the same grid on two crops
//                                                             `frame_stride` frames apart
//   consecutive.<coder>.cosine                                of their max-pooled representations
// and the orderings the criteria check, positive when BCE is the more stable coder:
//   bce_advantage.<coder>.support_overlap = overlap(bce) − overlap(coder)
//   bce_advantage.<coder>.normalized_msd  = normalized_msd(coder) − normalized_msd(bce)
// (for the grid-shift measures; the consecutive-frame ones under consecutive_bce_advantage.*).
#include <set>

#include "recognition/dictionary.hpp"
#include "recognition/normalization.hpp"
#include "recognition/pooling.hpp"
#include "recognition/stability.hpp"
#include "runner/runner_context.hpp"
#include "scenarios/scenario_metrics.hpp"
#include "scenarios/scenario_report.hpp"
#include "sim/exploration/exploration_session.hpp"

namespace icub::scenarios {
namespace {

recognition::CoderOptions coder_options(recognition::CoderType type,
                                        const recognition::CoderOptions& base) {
  recognition::CoderOptions options = base;
  options.type = type;
  return options;
}

}  // namespace

void run_stability(RunContext& c) {
  const StabilityExperiment& experiment = c.spec.stability;
  std::vector<cv::Mat> crops;
  std::vector<double> times;
  for (std::size_t i = 0; i < experiment.objects.size(); ++i) {
    c.event(c.clock, "command", "show " + experiment.objects[i]);
    c.log("stability: showing " + experiment.objects[i]);
    auto session = sim::make_human_session({.common = {
                                                .scene_path = c.spec.world.scene,
                                                .object = experiment.objects[i],
                                                .seed = session_seed(c.spec.seed, i),
                                                .day = c.spec.world.day,
                                                .duration_s = experiment.seconds,
                                                .outputs = {.frame_rate = c.spec.world.frame_rate},
                                            }});
    int index = 0;
    std::vector<cv::Mat> object_crops;
    while (!session->done()) {
      const sim::Frame frame = session->next_frame();
      FrameRecord rec{c.clock + frame.t, experiment.objects[i], "", "", frame.box_detected,
                      frame.iou};
      c.result.frames.push_back(rec);
      if (c.options.video) {
        cv::Mat image = frame.rgb.clone();
        draw_overlay(image, rec);
        c.result.video_frames.push_back(image);
      }
      if (index++ % experiment.frame_stride != 0 || frame.crop.empty()) continue;
      if (object_crops.empty() && c.want_picture()) {
        c.result.pictures.push_back(
            annotated_picture(frame.rgb, rec, experiment.objects[i] + ": the crops' box"));
      }
      object_crops.push_back(frame.crop);
      times.push_back(rec.t);
    }
    // A separator between objects: consecutive pairs never span two sessions.
    crops.insert(crops.end(), object_crops.begin(), object_crops.end());
    crops.push_back(cv::Mat());
    times.push_back(0);
    c.clock += experiment.seconds;
  }
  std::vector<cv::Mat> usable;
  for (const auto& crop : crops)
    if (!crop.empty()) usable.push_back(crop);
  if (usable.size() < 2) {
    throw Error("fewer than two crops: the motion detector found no object")
        .file(c.spec.source_file);
  }

  // One dictionary for every coder, from the crops' descriptors.
  const recognition::DenseSift sift(c.spec.pipeline.sift);
  std::vector<recognition::Descriptors> descriptors(crops.size());  // empty for the separators
  for (std::size_t i = 0; i < crops.size(); ++i)
    if (!crops[i].empty()) descriptors[i] = sift.compute(crops[i]);
  const Eigen::MatrixXf all = recognition::sample_descriptors(
      descriptors, c.spec.pipeline.dictionary, /*spread_over_images=*/false);
  const auto start = std::chrono::steady_clock::now();
  const auto dictionary = std::make_shared<const recognition::Dictionary>(
      recognition::learn_dictionary(all, c.spec.pipeline.dictionary));
  c.result.metrics["fit_ms"] = wall_ms_since(start);
  c.event(c.clock, "learn",
          "dictionary of " + std::to_string(dictionary->size()) + " atoms from " +
              std::to_string(usable.size()) + " crops");

  auto& m = c.result.metrics;
  m["crops"] = static_cast<double>(usable.size());
  recognition::StabilityOptions shift_options;
  shift_options.shift = experiment.shift;
  shift_options.sift = c.spec.pipeline.sift;
  recognition::PoolingOptions max_pooling;  // cosine of max-pooled representations, levels 0–2
  const auto pooler = recognition::make_pooler(max_pooling);
  const std::string main_coder = recognition::to_string(c.spec.pipeline.coder.type);
  for (const recognition::CoderType type : experiment.coders) {
    const std::string name = recognition::to_string(type);
    const auto coder =
        recognition::make_coder(coder_options(type, c.spec.pipeline.coder), dictionary);
    const auto shifted = recognition::measure_stability(usable, {coder.get()}, shift_options);
    const recognition::CodeStability& s = shifted.per_coder.begin()->second;
    m["shift." + name + ".msd"] = s.msd;
    m["shift." + name + ".normalized_msd"] = s.normalized_msd;
    m["shift." + name + ".support_overlap"] = s.support_overlap;

    CodePairStability sum;
    double cosine = 0;
    int pairs = 0;
    std::optional<recognition::Codes> previous;
    recognition::Representation previous_z;
    for (std::size_t i = 0; i < crops.size(); ++i) {
      if (crops[i].empty()) {
        previous.reset();
        continue;
      }
      recognition::Codes codes = coder->encode(descriptors[i].values);
      recognition::Representation z =
          pooler->pool({codes, descriptors[i].keypoints, descriptors[i].image_width,
                        descriptors[i].image_height});
      recognition::normalize(z, c.spec.pipeline.normalization);
      if (previous && previous->cols() == codes.cols()) {
        const CodePairStability pair = compare_consecutive_codes(*previous, codes);
        const double cos = cosine_similarity(previous_z, z);
        sum.msd += pair.msd;
        sum.normalized_msd += pair.normalized_msd;
        sum.support_overlap += pair.support_overlap;
        cosine += cos;
        ++pairs;
        if (name == main_coder)
          c.result.stability.push_back({times[i], pair.msd, pair.support_overlap, cos});
      }
      previous = std::move(codes);
      previous_z = std::move(z);
    }
    if (pairs > 0) {
      m["consecutive." + name + ".msd"] = sum.msd / pairs;
      m["consecutive." + name + ".normalized_msd"] = sum.normalized_msd / pairs;
      m["consecutive." + name + ".support_overlap"] = sum.support_overlap / pairs;
      m["consecutive." + name + ".cosine"] = cosine / pairs;
    }
    c.event(c.clock, "note",
            name + ": shift overlap " + std::to_string(s.support_overlap) + ", normalized msd " +
                std::to_string(s.normalized_msd));
  }
  if (m.contains("shift.bce.support_overlap")) {
    for (const recognition::CoderType type : experiment.coders) {
      const std::string name = recognition::to_string(type);
      if (type == recognition::CoderType::bce) continue;
      for (const char* prefix : {"shift.", "consecutive."}) {
        const std::string p = prefix;
        const std::string out = p == "shift." ? "bce_advantage." : "consecutive_bce_advantage.";
        if (!m.contains(p + name + ".support_overlap") || !m.contains(p + "bce.support_overlap"))
          continue;
        m[out + name + ".support_overlap"] =
            m[p + "bce.support_overlap"] - m[p + name + ".support_overlap"];
        m[out + name + ".normalized_msd"] =
            m[p + name + ".normalized_msd"] - m[p + "bce.normalized_msd"];
      }
    }
  }
}

}  // namespace icub::scenarios
