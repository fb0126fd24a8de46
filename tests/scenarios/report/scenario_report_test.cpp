// Scenario reports: criteria, report.json round trip, report.md and its pictures, atomic and
// all-or-nothing writing, overlays, JUnit XML parsed back (scenarios/scenario_report.hpp).
#include "scenarios/scenario_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "scenarios/report/report_test_support.hpp"
#include "scenarios/report/xml_test_parser.hpp"
#include "scenarios/report_plots.hpp"
#include "support/run_command.hpp"

namespace icub::scenarios {
namespace {

using icub::testing::files_under;
using icub::testing::make_result;
using icub::testing::parse_xml;
using icub::testing::read_text_file;
using icub::testing::TemporaryDirectory;
using icub::testing::XmlElement;
using ::testing::HasSubstr;

TEST(ReportCriteria, EveryOperatorComparesAsWritten) {
  EXPECT_TRUE(compare(0.8, ">=", 0.8));
  EXPECT_FALSE(compare(0.79, ">=", 0.8));
  EXPECT_TRUE(compare(0.81, ">", 0.8));
  EXPECT_FALSE(compare(0.8, ">", 0.8));
  EXPECT_TRUE(compare(1.5, "<=", 1.5));
  EXPECT_FALSE(compare(1.51, "<=", 1.5));
  EXPECT_TRUE(compare(1.4, "<", 1.5));
  EXPECT_FALSE(compare(1.5, "<", 1.5));
  EXPECT_TRUE(compare(0.1 + 0.2, "==", 0.3));  // within the 1e-9 relative tolerance
  EXPECT_FALSE(compare(0.31, "==", 0.3));
  EXPECT_TRUE(compare(0.31, "!=", 0.3));
  EXPECT_FALSE(compare(0.1 + 0.2, "!=", 0.3));
  EXPECT_THROW(compare(1, "=>", 1), Error);
  EXPECT_FALSE(is_criterion_op("="));
}

TEST(ReportCriteria, EvaluateLooksUpTheMetricAndJudgesIt) {
  const std::map<std::string, double> metrics = {{"voted_accuracy", 0.9}, {"broken", NAN}};
  const CriterionResult pass = evaluate_criterion("voted_accuracy", ">=", 0.8, "fraction", metrics);
  EXPECT_TRUE(pass.success);
  ASSERT_TRUE(pass.actual);
  EXPECT_DOUBLE_EQ(*pass.actual, 0.9);
  EXPECT_EQ(pass.units, "fraction");
  EXPECT_FALSE(evaluate_criterion("voted_accuracy", "<", 0.8, "", metrics).success);

  const CriterionResult missing = evaluate_criterion("reaction_time_s", "<=", 1.5, "s", metrics);
  EXPECT_FALSE(missing.success);
  EXPECT_FALSE(missing.actual);
  EXPECT_THAT(describe(missing), HasSubstr("reaction_time_s: not produced by the run"));

  EXPECT_FALSE(evaluate_criterion("broken", "!=", 1, "", metrics).success);  // NaN never passes
  try {
    evaluate_criterion("voted_accuracy", "~", 1, "", metrics);
    FAIL() << "an unknown operator must be rejected";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    EXPECT_THAT(e.what(), HasSubstr("voted_accuracy"));
  }
}

TEST(ReportCriteria, SuccessNeedsAtLeastOneCriterionAndAllOfThem) {
  ScenarioResult r = make_result();
  EXPECT_FALSE(r.success());  // reaction_time_s 1.25 > 1.0
  EXPECT_THAT(describe(r.criteria[1]),
              HasSubstr("reaction_time_s = 1.25 s, needs <= 1 s: failure"));
  r.criteria[1].value = 1.5;
  evaluate_criteria(r);
  EXPECT_TRUE(r.success());
  r.criteria.clear();
  EXPECT_FALSE(r.success());
}

TEST(ReportWriting, JsonRoundTripsMetricsCriteriaAndRunDetails) {
  const ScenarioResult r = make_result();
  TemporaryDirectory temporary;
  const ReportFiles files = write_report(r, temporary.path() / "run");
  const nlohmann::json j = nlohmann::json::parse(read_text_file(files.json.string()));

  ASSERT_EQ(j["metrics"].size(), r.metrics.size());
  for (const auto& [name, value] : r.metrics)
    EXPECT_EQ(j["metrics"][name].get<double>(), value) << name;
  ASSERT_EQ(j["criteria"].size(), r.criteria.size());
  for (std::size_t i = 0; i < r.criteria.size(); ++i) {
    const auto& c = j["criteria"][i];
    EXPECT_EQ(c["metric"], r.criteria[i].metric);
    EXPECT_EQ(c["op"], r.criteria[i].op);
    EXPECT_EQ(c["value"].get<double>(), r.criteria[i].value);
    EXPECT_EQ(c["actual"].get<double>(), *r.criteria[i].actual);
    EXPECT_EQ(c["status"], r.criteria[i].success ? "success" : "failure");
  }
  EXPECT_EQ(j["criteria"][1]["status"], "failure");
  EXPECT_EQ(j["name"], r.name);
  EXPECT_EQ(j["scenario"], r.scenario);
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["mode"], "human");
  EXPECT_EQ(j["realtime"], false);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["versions"]["mujoco"], "2.2.2");
  ASSERT_EQ(j["timeline"].size(), r.timeline.size());
  EXPECT_EQ(j["timeline"][4]["text"], "what → can (expected can)");
  EXPECT_EQ(j["frames"].size(), r.frames.size());
  EXPECT_EQ(j["frames"][3]["box"][2], 80.0);
  EXPECT_EQ(j["confusion"], r.confusion);
  EXPECT_EQ(j["stability"].size(), r.stability.size());
}

TEST(ReportWriting, MissingAndNonFiniteValuesBecomeNull) {
  ScenarioResult r = make_result();
  r.metrics["broken"] = NAN;
  r.criteria.push_back({"not_measured", ">=", 1, "", std::nullopt, false});
  evaluate_criteria(r);
  const nlohmann::json j = report_json(r);
  EXPECT_TRUE(j["metrics"]["broken"].is_null());
  EXPECT_TRUE(j["criteria"][3]["actual"].is_null());
  EXPECT_EQ(j["criteria"][3]["status"], "failure");
  EXPECT_NO_THROW(nlohmann::json::parse(j.dump()));
}

TEST(ReportWriting, MarkdownShowsEveryPictureAndThePicturesAreSane) {
  const ScenarioResult r = make_result();
  TemporaryDirectory temporary;
  const ReportFiles files = write_report(r, temporary.path());
  EXPECT_EQ(files_under(temporary.path()),
            (std::vector<std::string>{"pictures/confusion.png", "pictures/frame_01.png",
                                      "pictures/frame_02.png", "pictures/reaction_times.png",
                                      "pictures/stability.png", "pictures/timeline.png",
                                      "report.html", "report.json", "report.md"}));
  const std::string md = read_text_file(files.markdown.string());
  EXPECT_THAT(md, HasSubstr("# Scenario report: on-the-fly-human"));
  EXPECT_THAT(md, HasSubstr("**FAILURE**"));
  EXPECT_THAT(md, HasSubstr("| reaction_time_s | <= 1 s | 1.25 s | ❌ failure |"));
  EXPECT_THAT(md, HasSubstr("what → can (expected can)"));
  for (const auto& picture : files.pictures) {
    const std::string relative = std::filesystem::relative(picture, temporary.path()).string();
    EXPECT_THAT(md, HasSubstr("](" + relative + ")"));
    const cv::Mat image = cv::imread(picture.string());
    ASSERT_FALSE(image.empty()) << picture;
    EXPECT_GE(image.cols, 150) << picture;
    EXPECT_GE(image.rows, 100) << picture;
    EXPECT_LE(image.cols, 2000) << picture;
    EXPECT_LE(image.rows, 2000) << picture;
    // Not a blank canvas: a plot has ink on it.
    cv::Mat grey;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey < 200), 100) << picture;
  }
  EXPECT_EQ(cv::imread((temporary.path() / "pictures/frame_01.png").string()).size(),
            cv::Size(320, 240));
}

TEST(ReportWriting, HtmlIsWellFormedAndShowsThePictures) {
  ScenarioResult r = make_result();
  r.timeline.push_back({2.0, "note", "a <tag> & \"quote\""});
  TemporaryDirectory temporary;
  const ReportFiles files = write_report(r, temporary.path());
  std::string html = read_text_file(files.html.string());
  const std::string doctype = "<!DOCTYPE html>\n";
  ASSERT_EQ(html.compare(0, doctype.size(), doctype), 0);
  const XmlElement root = parse_xml(html.substr(doctype.size()));  // XHTML-compatible
  EXPECT_EQ(root.name, "html");
  int images = 0;
  std::vector<const XmlElement*> stack = {&root};
  std::vector<std::string> texts;
  while (!stack.empty()) {
    const XmlElement* e = stack.back();
    stack.pop_back();
    if (e->name == "img") {
      ++images;
      EXPECT_TRUE(std::filesystem::exists(temporary.path() / e->attributes.at("src")));
    }
    texts.push_back(e->text);
    for (const XmlElement& c : e->children) stack.push_back(&c);
  }
  EXPECT_EQ(images, static_cast<int>(files.pictures.size()));
  EXPECT_NE(std::find(texts.begin(), texts.end(), "a <tag> & \"quote\""), texts.end());
}

TEST(ReportWriting, RewritingADirectoryDropsTheOlderRunsExtraPicturesOnly) {
  TemporaryDirectory temporary;
  ScenarioResult r = make_result();
  write_report(r, temporary.path());
  { std::ofstream(temporary.path() / "pictures" / "mine.png") << "not ours"; }
  r.pictures.pop_back();       // frame_02.png is not shown any more
  r.reaction_times_s.clear();  // nor the histogram
  write_report(r, temporary.path());
  EXPECT_EQ(files_under(temporary.path()),
            (std::vector<std::string>{"pictures/confusion.png", "pictures/frame_01.png",
                                      "pictures/mine.png", "pictures/stability.png",
                                      "pictures/timeline.png", "report.html", "report.json",
                                      "report.md"}));
}

TEST(ReportWriting, UnwritableDirectoryIsAnErrorAndCreatesNothing) {
  TemporaryDirectory temporary;
  { std::ofstream(temporary.path() / "a-file") << "x"; }
  const auto target = temporary.path() / "a-file" / "report";
  try {
    write_report(make_result(), target);
    FAIL() << "writing under a regular file must fail";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("a-file"));
    EXPECT_THAT(e.what(), HasSubstr("not a directory"));
  }
  EXPECT_EQ(files_under(temporary.path()), std::vector<std::string>{"a-file"});

  if (geteuid() != 0) {  // root ignores permission bits
    const auto locked = temporary.path() / "locked";
    std::filesystem::create_directory(locked);
    std::filesystem::permissions(
        locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    EXPECT_THROW(write_report(make_result(), locked / "run"), Error);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
    EXPECT_TRUE(std::filesystem::is_empty(locked));
  }
}

TEST(ReportWriting, AFailureHalfwayRemovesWhatThisCallWrote) {
  TemporaryDirectory temporary;
  // report.md cannot be renamed onto an existing non-empty directory: the last file fails.
  std::filesystem::create_directories(temporary.path() / "report.md" / "blocker");
  try {
    write_report(make_result(), temporary.path());
    FAIL() << "the report must fail on report.md";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("report.md"));
  }
  EXPECT_TRUE(
      files_under(temporary.path()).empty());  // no pictures, no report.json, no temporaries
  EXPECT_FALSE(std::filesystem::exists(temporary.path() / "pictures"));
}

TEST(ReportWriting, BadResultIsAnErrorBeforeAnyFile) {
  ScenarioResult r = make_result();
  r.confusion.pop_back();  // 2 rows for 3 labels
  TemporaryDirectory temporary;
  try {
    write_report(r, temporary.path() / "run");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("ScenarioResult.confusion"));
  }
  EXPECT_FALSE(std::filesystem::exists(temporary.path() / "run"));
}

TEST(ReportOverlay, BoxIsGreenWhenRightAndRedWhenWrong) {
  FrameRecord record;
  record.truth = "mug";
  record.voted = "mug";
  record.predicted = "mug";
  record.box = perception::ImageBox{60, 60, 80, 80};
  cv::Mat right(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  draw_overlay(right, record);
  const cv::Vec3b edge_right = right.at<cv::Vec3b>(100, 60);  // left edge of the box
  EXPECT_GT(edge_right[1], 150);
  EXPECT_LT(edge_right[2], 60);
  record.voted = "ball";
  cv::Mat wrong(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  draw_overlay(wrong, record);
  const cv::Vec3b edge_wrong = wrong.at<cv::Vec3b>(100, 60);
  EXPECT_GT(edge_wrong[2], 150);
  EXPECT_LT(edge_wrong[1], 60);
  cv::Mat grey(10, 10, CV_8UC1);
  EXPECT_THROW(draw_overlay(grey, record), Error);
}

TEST(ReportPlots, MismatchedSeriesIsAnError) {
  EXPECT_THROW(draw_line_plot({{"a", {1, 2}, {1}}}, {}), Error);
  const cv::Mat empty_plot = draw_line_plot({}, {.title = "nothing"});
  EXPECT_EQ(empty_plot.size(), cv::Size(720, 260));
  const cv::Mat histogram = draw_histogram({1, 1, 1, 2}, {.bins = 2});
  EXPECT_EQ(histogram.type(), CV_8UC3);
}

TEST(ReportXmlChecker, RejectsWhatIsNotWellFormed) {  // the checker below must be able to fail
  using icub::testing::parse_xml;
  EXPECT_NO_THROW(parse_xml("<?xml version=\"1.0\"?>\n<a x=\"&lt;&amp;\"><b/>t&#233;</a>"));
  EXPECT_EQ(parse_xml("<a x=\"&lt;&amp;&quot;\"/>").attributes.at("x"), "<&\"");
  for (const char* bad : {"<a><b></a>", "<a x=\"<\"/>", "<a>&</a>", "<a>&nope;</a>", "<a/><b/>",
                          "<a>\x01</a>", "<a x=1/>", "<a", "<a x=\"1\" x=\"2\"/>"})
    EXPECT_THROW(parse_xml(bad), std::runtime_error) << bad;
}

TEST(ReportJunit, OneTestcasePerCriterionFailuresCarryActualAndThreshold) {
  ScenarioResult r = make_result();
  r.name = "odd <name> & \"quotes\" 'too'";
  r.criteria.push_back({"ctrl\x01metric<&>", ">=", 1, "s", std::nullopt, false});
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "junit.xml";
  write_junit(r, file);
  const XmlElement suites = parse_xml(read_text_file(file.string()));
  EXPECT_EQ(suites.name, "testsuites");
  EXPECT_EQ(suites.attributes.at("tests"), "4");
  EXPECT_EQ(suites.attributes.at("failures"), "2");
  ASSERT_EQ(suites.all("testsuite").size(), 1u);
  const XmlElement& suite = *suites.all("testsuite")[0];
  EXPECT_EQ(suite.attributes.at("name"), r.name);  // escaped and decoded back unchanged
  EXPECT_EQ(suite.attributes.at("tests"), "4");
  EXPECT_EQ(suite.attributes.at("failures"), "2");
  const auto testcases = suite.all("testcase");
  ASSERT_EQ(testcases.size(), 4u);
  EXPECT_EQ(testcases[0]->attributes.at("name"), "voted_accuracy >= 0.8 fraction");
  EXPECT_EQ(testcases[0]->attributes.at("classname"), "icub-twin." + r.name);
  std::vector<std::string> messages;
  for (const XmlElement* c : testcases)
    for (const XmlElement* f : c->all("failure")) {
      messages.push_back(f->attributes.at("message"));
      EXPECT_EQ(f->text, f->attributes.at("message"));
    }
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0], "reaction_time_s = 1.25 s, needs <= 1 s: failure");
  EXPECT_EQ(messages[1], "ctrlmetric<&>: not produced by the run (needs >= 1 s): failure");
  const auto properties = suite.all("properties");
  ASSERT_EQ(properties.size(), 1u);
  EXPECT_EQ(properties[0]->all("property").size(), 4u + r.versions.size());
}

TEST(ReportJunit, NoCriteriaIsOneFailingTestcase) {
  ScenarioResult r = make_result();
  r.criteria.clear();
  const XmlElement suites = parse_xml(junit_xml(r));
  const auto testcases = suites.all("testsuite")[0]->all("testcase");
  ASSERT_EQ(testcases.size(), 1u);
  EXPECT_EQ(testcases[0]->attributes.at("name"), "criteria");
  EXPECT_EQ(testcases[0]->all("failure").size(), 1u);
  EXPECT_EQ(suites.attributes.at("failures"), "1");
}

}  // namespace
}  // namespace icub::scenarios
