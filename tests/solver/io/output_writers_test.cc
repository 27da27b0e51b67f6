// The writers on their own, not only through the CLI: trajectory.csv, trajectory.json,
// report.json and manipulability.svg from one Fig. 3 plan.
#include <manipopt/solver/io/output_writers.h>

#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

class OutputWritersTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedProblem(
        LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml",
                    {"output.dt=0.5"}));
    result_ = new PlanResult(Planner(loaded_->spec, loaded_->robot, loaded_->geometry).Plan());
  }
  static void TearDownTestSuite() {
    delete result_;
    delete loaded_;
  }
  static LoadedProblem* loaded_;
  static PlanResult* result_;
};
LoadedProblem* OutputWritersTest::loaded_ = nullptr;
PlanResult* OutputWritersTest::result_ = nullptr;

std::vector<std::string> Split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, separator);) cells.push_back(cell);
  return cells;
}

TEST_F(OutputWritersTest, CsvHasAHeaderAndOneRowPerSample) {
  std::ostringstream out;
  WriteTrajectoryCsv(result_->optimized_samples, *loaded_->robot, out);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = Split(line, ',');
  const std::vector<std::string> names = loaded_->robot->joint_names();
  ASSERT_EQ(header.size(), 1 + 3 * names.size() + 2);
  EXPECT_EQ(header[0], "t");  // then every position, every velocity, every acceleration
  const size_t n = names.size();
  EXPECT_EQ(header[1], names[0] + "_pos");
  EXPECT_EQ(header[n], names[n - 1] + "_pos");
  EXPECT_EQ(header[n + 1], names[0] + "_vel");
  EXPECT_EQ(header[2 * n + 1], names[0] + "_acc");
  EXPECT_EQ(header[header.size() - 2], "manipulability");
  EXPECT_EQ(header.back(), "sigma_min");
  size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    const std::vector<std::string> cells = Split(line, ',');
    ASSERT_EQ(cells.size(), header.size()) << line;
    EXPECT_DOUBLE_EQ(std::stod(cells[0]), result_->optimized_samples.times[rows]);
    EXPECT_DOUBLE_EQ(std::stod(cells[1]), result_->optimized_samples.positions[rows][0]);
  }
  EXPECT_EQ(rows, result_->optimized_samples.times.size());
  EXPECT_EQ(rows, 21u);  // 10 s at 0.5 s, both ends
}

TEST_F(OutputWritersTest, TrajectoryJsonIsTheRosJointTrajectoryLayout) {
  std::ostringstream out;
  WriteTrajectoryJson(result_->optimized_samples, *loaded_->robot, out);
  const YAML::Node json = YAML::Load(out.str());  // JSON is YAML
  ASSERT_EQ(json["joint_names"].size(), 6u);
  EXPECT_EQ(json["joint_names"][0].as<std::string>(), loaded_->robot->joint_names()[0]);
  const YAML::Node points = json["points"];
  ASSERT_EQ(points.size(), result_->optimized_samples.times.size());
  const YAML::Node last = points[points.size() - 1];
  EXPECT_EQ(last["positions"].size(), 6u);
  EXPECT_EQ(last["velocities"].size(), 6u);
  EXPECT_EQ(last["accelerations"].size(), 6u);
  EXPECT_DOUBLE_EQ(last["time_from_start"].as<double>(), 10.0);
  EXPECT_DOUBLE_EQ(last["positions"][2].as<double>(), loaded_->spec.goal.position[2]);
}

TEST_F(OutputWritersTest, ReportJsonCarriesStatusRequirementsAndFigures) {
  std::ostringstream out;
  WriteReportJson(result_->report, out);
  const YAML::Node json = YAML::Load(out.str());
  EXPECT_EQ(json["status"].as<std::string>(), "solved");
  EXPECT_EQ(json["method"].as<std::string>(), "gp_manipulability");
  EXPECT_EQ(json["iterations"].as<int>(), result_->report.iterations);
  EXPECT_DOUBLE_EQ(json["m_max"].as<double>(), result_->report.m_max);
  EXPECT_DOUBLE_EQ(json["manipulability"]["optimized"]["avg"].as<double>(),
                   result_->report.manipulability_optimized.avg);
  ASSERT_EQ(json["requirements"].size(), 12u);
  EXPECT_EQ(json["requirements"][0]["name"].as<std::string>(), "solver_usable");
  EXPECT_TRUE(json["requirements"][8]["met"].as<bool>());
  EXPECT_TRUE(json["timing_ms"]["total"].IsDefined());
}

TEST_F(OutputWritersTest, SvgIsOneDocumentWithBothCurvesAndAnEscapedTitle) {
  std::ostringstream out;
  WriteManipulabilitySvg(*result_, "fig3 <m(t)> & \"σ\"", "m³", out);
  const std::string svg = out.str();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  EXPECT_THAT(svg, HasSubstr("fig3 &lt;m(t)&gt; &amp; \"σ\""));
  size_t polylines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1)) {
    ++polylines;
  }
  EXPECT_GE(polylines, 4u);  // m(t) and σ_min(t), initial and optimised
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  // The m axis has its unit, and a dashed line marks m_max.
  EXPECT_THAT(svg, HasSubstr(">manipulability m [m³]</text>"));
  EXPECT_THAT(svg, HasSubstr(">m_max " + std::to_string(result_->report.m_max).substr(0, 5)));
}

TEST_F(OutputWritersTest, TheManipulabilityUnitFollowsTheRowsAndTheJoints) {
  EXPECT_EQ(ManipulabilityUnit(*loaded_->robot, ManipulabilityRows::kAll), "m³");
  EXPECT_EQ(ManipulabilityUnit(*loaded_->robot, ManipulabilityRows::kTranslational), "m³");
  EXPECT_EQ(ManipulabilityUnit(*loaded_->robot, ManipulabilityRows::kRotational), "1");
  EXPECT_EQ(ManipulabilityUnit(test::PrismaticArm(), ManipulabilityRows::kAll), "mixed units");
}

}  // namespace
}  // namespace manipopt
