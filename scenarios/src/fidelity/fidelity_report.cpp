// The fidelity report (see fidelity_report.hpp).
#include "scenarios/fidelity_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

using recognition::CoderType;
using recognition::ComparisonReport;
using recognition::PoolingType;

PaperFigure figure(std::string section, std::string method, CoderType coder, PoolingType pooling,
                   std::vector<int> levels, double percent) {
  return {std::move(section), std::move(method), coder, pooling, std::move(levels), percent / 100};
}

// Table 3 (iCubWorld 1.0) has one column per mode; Table 4 is the Categorization set, human mode,
// test on an instance not seen in training. The no-pyramid figures are given in the text for
// iCubWorld 1.0 only.
std::vector<PaperFigure> figures_of(FidelitySet set) {
  using enum CoderType;
  using enum PoolingType;
  const std::vector<int> pyramid{0, 1, 2};
  const int column = set == FidelitySet::icubworld1_robot   ? 0
                     : set == FidelitySet::icubworld1_human ? 1
                                                            : 2;
  struct Line {
    const char* section;
    const char* method;
    CoderType coder;
    PoolingType pooling;
    std::vector<int> levels;
    double percent[3];  // robot mode, human mode, categorization (< 0: not reported)
  };
  const std::vector<Line> lines{
      {"coding", "BOW + max", vq, max, pyramid, {82.8, 69.4, 43.6}},
      {"coding", "SC + max", sc, max, pyramid, {84.1, 75.4, 47.7}},
      {"coding", "LLC + max", llc, max, pyramid, {84.7, 73.2, 43.8}},
      {"coding", "BCE + max", bce, max, pyramid, {84.3, 74.9, 46.0}},
      {"pooling", "max (LLC)", llc, max, pyramid, {83.3, 75.37, 43.8}},
      {"pooling", "MWL (LLC)", llc, mwl, pyramid, {84.2, 76.7, 45.7}},
      {"pooling", "MLCW (LLC)", llc, mlcw, pyramid, {87.1, 78.3, 49.4}},
      {"pooling", "BCE + MLCW", bce, mlcw, pyramid, {88.5, 79.6, 50.1}},
      {"no pyramid", "max (LLC, level 0)", llc, max, {0}, {70.1, 65.9, -1}},
      {"no pyramid", "MWL (LLC, level 0)", llc, mwl, {0}, {78.0, 68.3, -1}},
      {"no pyramid", "MLCW (feature space only)", llc, mlcw_fsr, {}, {81.9, 73.3, -1}},
  };
  std::vector<PaperFigure> figures;
  for (const Line& l : lines)
    if (l.percent[column] >= 0)
      figures.push_back(
          figure(l.section, l.method, l.coder, l.pooling, l.levels, l.percent[column]));
  return figures;
}

// The spread row of a method: same coder, pooling and levels, no ablation settings.
const recognition::RowSpread* find_row(const std::vector<recognition::RowSpread>& rows,
                                       const PaperFigure& f) {
  for (const recognition::RowSpread& row : rows)
    if (row.external.empty() && row.method.coder == f.coder && row.method.pooling == f.pooling &&
        row.method.levels == f.levels && row.method.settings.empty())
      return &row;
  return nullptr;
}

std::string points(double fraction, bool sign = false) {
  char text[32];
  std::snprintf(text, sizeof text, sign ? "%+.1f" : "%.1f", 100 * fraction);
  return text;
}

std::string twin_cell(double mean, double std, int seeds) {
  return seeds > 1 ? points(mean) + " ± " + points(std) : points(mean);
}

std::string method_name(const PaperFigure& f) {
  std::string levels;
  for (int l : f.levels) {
    if (!levels.empty()) levels += ',';
    levels += std::to_string(l);
  }
  return recognition::to_string(f.coder) + "+" + recognition::to_string(f.pooling) +
         (levels.empty() ? "" : " L" + levels);
}

}  // namespace

std::string to_string(FidelitySet set) {
  switch (set) {
    case FidelitySet::icubworld1_robot:
      return "iCubWorld 1.0, robot mode";
    case FidelitySet::icubworld1_human:
      return "iCubWorld 1.0, human mode";
    case FidelitySet::categorization:
      return "iCubWorld Categorization, new instance (human mode)";
  }
  return "?";
}

const std::vector<PaperFigure>& paper_figures(FidelitySet set) {
  static const std::vector<PaperFigure> robot = figures_of(FidelitySet::icubworld1_robot);
  static const std::vector<PaperFigure> human = figures_of(FidelitySet::icubworld1_human);
  static const std::vector<PaperFigure> categorization = figures_of(FidelitySet::categorization);
  return set == FidelitySet::icubworld1_robot   ? robot
         : set == FidelitySet::icubworld1_human ? human
                                                : categorization;
}

int FidelityTable::rows_within() const {
  int n = 0;
  for (const FidelityRow& r : rows) n += r.within ? 1 : 0;
  return n;
}

FidelityTable fidelity_table(FidelitySet set, const std::vector<ComparisonReport>& runs,
                             const std::string& twin_data, double tolerance) {
  if (runs.empty()) throw Error("no comparison to report").field("runs");
  FidelityTable table;
  table.set = set;
  table.twin_data = twin_data;
  table.seeds = static_cast<int>(runs.size());
  table.tolerance = tolerance;
  // Mean, spread and the paired lift over max pooling per row (recognition/comparison.hpp).
  const std::vector<recognition::RowSpread> spread = recognition::accuracy_spread(runs);
  for (const PaperFigure& f : paper_figures(set)) {
    const recognition::RowSpread* twin = find_row(spread, f);
    if (twin == nullptr)
      throw Error("the comparison has no row " + method_name(f) + " (needed for '" + f.method +
                  "'); run it with the paper's methods")
          .field("methods");
    FidelityRow row;
    row.real = f;
    row.twin_mean = twin->mean;
    row.twin_std = twin->std;
    row.within = std::abs(row.difference()) <= tolerance + 1e-12;
    table.rows.push_back(row);
    if (f.section != "pooling" || f.coder != CoderType::llc) continue;
    if (f.pooling == PoolingType::max) table.real_lift -= f.accuracy;
    if (f.pooling == PoolingType::mlcw) {
      table.real_lift += f.accuracy;
      table.twin_lift_mean = twin->lift_mean.value_or(0.0);
      table.twin_lift_std = twin->lift_std.value_or(0.0);
    }
  }
  return table;
}

std::string to_markdown(const std::vector<FidelityTable>& tables) {
  std::ostringstream out;
  for (const FidelityTable& t : tables) {
    out << "### " << to_string(t.set) << "\n\nTwin: " << t.twin_data << "; " << t.seeds
        << (t.seeds == 1 ? " seed" : " seeds (mean ± standard deviation)") << ". Accuracy in %.\n\n"
        << "| section | method | real | twin | twin − real | within ±" << points(t.tolerance)
        << " |\n|---|---|---|---|---|---|\n";
    for (const FidelityRow& r : t.rows)
      out << "| " << r.real.section << " | " << r.real.method << " | " << points(r.real.accuracy)
          << " | " << twin_cell(r.twin_mean, r.twin_std, t.seeds) << " | "
          << points(r.difference(), true) << " | " << (r.within ? "yes" : "**no**") << " |\n";
    out << "\nMLCW over max pooling (LLC codes, pyramid): real " << points(t.real_lift, true)
        << ", twin " << points(t.twin_lift_mean, true);
    if (t.seeds > 1) out << " ± " << points(t.twin_lift_std);
    out << " — at least half the real lift (" << points(0.5 * t.real_lift, true)
        << "): " << (t.lift_at_least_half() ? "yes" : "**no**") << "\n\n";
  }
  out << "Summary:\n";
  for (const FidelityTable& t : tables)
    out << "- " << to_string(t.set) << ": " << t.rows_within() << " of " << t.rows.size()
        << " rows within ±" << points(t.tolerance) << " points; MLCW lift "
        << (t.lift_at_least_half() ? "at least" : "below") << " half the real one\n";
  return out.str();
}

nlohmann::json to_json(const std::vector<FidelityTable>& tables) {
  nlohmann::json json = {{"tables", nlohmann::json::array()}};
  for (const FidelityTable& t : tables) {
    nlohmann::json table = {{"set", to_string(t.set)},
                            {"twin_data", t.twin_data},
                            {"seeds", t.seeds},
                            {"tolerance", t.tolerance},
                            {"rows", nlohmann::json::array()},
                            {"rows_within", t.rows_within()}};
    for (const FidelityRow& r : t.rows)
      table["rows"].push_back({{"section", r.real.section},
                               {"method", r.real.method},
                               {"coder", recognition::to_string(r.real.coder)},
                               {"pooling", recognition::to_string(r.real.pooling)},
                               {"levels", r.real.levels},
                               {"real", r.real.accuracy},
                               {"twin_mean", r.twin_mean},
                               {"twin_std", r.twin_std},
                               {"difference", r.difference()},
                               {"within", r.within}});
    table["lift"] = {{"real", t.real_lift},
                     {"twin_mean", t.twin_lift_mean},
                     {"twin_std", t.twin_lift_std},
                     {"at_least_half", t.lift_at_least_half()}};
    json["tables"].push_back(table);
  }
  return json;
}

}  // namespace icub::scenarios
