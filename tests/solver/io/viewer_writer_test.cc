// The data the viewer embeds: scene.json's frames against trajectory.csv and the kinematics, its
// nearest body against the clearances, and viewer.html's inlining and rewriting.
#include <manipopt/solver/io/viewer_writer.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/mesh.h>
#include <manipopt/solver/io/output_writers.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<double>> CsvRows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

Eigen::Isometry3d PoseOf(const YAML::Node& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << p[0].as<double>(), p[1].as<double>(), p[2].as<double>();
  pose.linear() =
      Eigen::Quaterniond(p[6].as<double>(), p[3].as<double>(), p[4].as<double>(), p[5].as<double>())
          .normalized()
          .toRotationMatrix();
  return pose;
}

// Fig. 4 (the UR10 over the table) written once, as manipopt solve writes it.
class ViewerWriterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedProblem(LoadProblem(
        std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig4_table_obstacle.yaml", {}));
    result_ = new PlanResult(Planner(loaded_->spec, loaded_->robot, loaded_->geometry).Plan());
    // No test is current here (test::ScratchPath needs one): the suite's own folder, one per
    // process, since ctest runs this suite's tests as parallel processes (one rewrites the page
    // another reads).
    out_ = new std::string(::testing::TempDir() + "/manipopt_ViewerWriterTest_fig4_" +
                           std::to_string(::getpid()));
    WriteOutputs(*result_, loaded_->spec, *loaded_->robot, *loaded_->geometry, "fig4", *out_);
    scene_ = new YAML::Node(YAML::LoadFile(*out_ + "/scene.json"));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete out_;
    delete result_;
    delete loaded_;
  }
  static LoadedProblem* loaded_;
  static PlanResult* result_;
  static std::string* out_;
  static YAML::Node* scene_;
};
LoadedProblem* ViewerWriterTest::loaded_ = nullptr;
PlanResult* ViewerWriterTest::result_ = nullptr;
std::string* ViewerWriterTest::out_ = nullptr;
YAML::Node* ViewerWriterTest::scene_ = nullptr;

TEST_F(ViewerWriterTest, EachFramesJointAnglesAreItsRowOfTrajectoryCsv) {
  const auto rows = CsvRows(Read(*out_ + "/trajectory.csv"));
  const YAML::Node frames = (*scene_)["frames"];
  ASSERT_GT(frames.size(), 100u);
  EXPECT_EQ(frames[0]["row"].as<int>(), 0);
  EXPECT_EQ(frames[frames.size() - 1]["row"].as<size_t>(), rows.size() - 1);
  const int n = loaded_->robot->num_joints();
  for (const YAML::Node& frame : frames) {
    const std::vector<double>& row = rows.at(frame["row"].as<size_t>());
    EXPECT_NEAR(frame["t"].as<double>(), row[0], 1e-6 * (1 + row[0]));
    ASSERT_EQ(frame["q"].size(), static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) EXPECT_EQ(frame["q"][j].as<double>(), row[1 + j]);  // exactly
  }
}

TEST_F(ViewerWriterTest, LinkAndBodyPosesTipAndEllipsoidAreTheKinematicsAtThoseAngles) {
  const RobotModel& robot = *loaded_->robot;
  const std::vector<RobotBody> bodies =
      BodiesFromUrdf(robot, *loaded_->geometry, {}, /*fixed_to_base=*/true);
  ASSERT_EQ((*scene_)["bodies"].size(), bodies.size());
  KinematicsData data(robot);
  for (const YAML::Node& frame : (*scene_)["frames"]) {
    Eigen::VectorXd q(robot.num_joints());
    for (int j = 0; j < q.size(); ++j) q[j] = frame["q"][j].as<double>();
    ComputeForwardKinematics(robot, q, &data);
    ASSERT_EQ(frame["links"].size(), robot.links().size());
    for (int l = 0; l < static_cast<int>(robot.links().size()); ++l) {
      const Eigen::Isometry3d expected = LinkPose(robot, data, l);
      const Eigen::Isometry3d written = PoseOf(frame["links"][l]);
      EXPECT_LT((written.translation() - expected.translation()).norm(), 1e-6);
      EXPECT_LT((written.linear() - expected.linear()).norm(), 1e-6);
    }
    // Each body where the page puts it (its link's pose, then its origin) is where the
    // kinematics put it.
    for (size_t b = 0; b < bodies.size(); ++b) {
      const YAML::Node body = (*scene_)["bodies"][b];
      ASSERT_EQ(body["name"].as<std::string>(), bodies[b].name);
      const Eigen::Isometry3d drawn =
          PoseOf(frame["links"][body["link"].as<int>()]) * PoseOf(body["origin"]);
      const Eigen::Isometry3d expected = BodyPose(robot, data, bodies[b]);
      EXPECT_LT((drawn.translation() - expected.translation()).norm(), 1e-6) << bodies[b].name;
      EXPECT_LT((drawn.linear() - expected.linear()).norm(), 1e-6) << bodies[b].name;
    }
    const Eigen::Vector3d tip(frame["tip"][0].as<double>(), frame["tip"][1].as<double>(),
                              frame["tip"][2].as<double>());
    EXPECT_LT((tip - data.tip_pose.translation()).norm(), 1e-6);
    // R diag(σ²) Rᵀ is J_v J_vᵀ.
    const YAML::Node e = frame["ellipsoid"];
    const Eigen::Matrix3d axes = Eigen::Quaterniond(e[6].as<double>(), e[3].as<double>(),
                                                    e[4].as<double>(), e[5].as<double>())
                                     .normalized()
                                     .toRotationMatrix();
    const Eigen::Vector3d sigma(e[0].as<double>(), e[1].as<double>(), e[2].as<double>());
    EXPECT_GE(sigma[0], sigma[1]);
    EXPECT_GE(sigma[1], sigma[2]);
    const Eigen::Matrix3d gram =
        data.jacobian.topRows<3>() * data.jacobian.topRows<3>().transpose();
    EXPECT_LT((axes * sigma.cwiseAbs2().asDiagonal() * axes.transpose() - gram).norm(),
              1e-5 * (1 + gram.norm()));
  }
}

TEST_F(ViewerWriterTest, TheNearestBodyHasTheLeastClearanceOfTheFrame) {
  const RobotModel& robot = *loaded_->robot;
  const CollisionScene scene = MakeCollisionScene(loaded_->spec, robot, *loaded_->geometry);
  KinematicsData data(robot);
  std::vector<BodyClearance> clearances;
  std::vector<PairClearance> pairs;
  int checked = 0;
  for (const YAML::Node& frame : (*scene_)["frames"]) {
    ASSERT_TRUE(frame["nearest"]) << "Fig. 4 has obstacles within range at every time";
    Eigen::VectorXd q(robot.num_joints());
    for (int j = 0; j < q.size(); ++j) q[j] = frame["q"][j].as<double>();
    ComputeForwardKinematics(robot, q, &data);
    ComputeClearances(robot, data, scene.bodies, scene.obstacles,
                      std::numeric_limits<double>::infinity(), &clearances);
    double least = std::numeric_limits<double>::infinity();
    std::string body;
    for (size_t b = 0; b < clearances.size(); ++b) {
      if (clearances[b].distance < least) {
        least = clearances[b].distance;
        body = scene.bodies[b].name;
      }
    }
    const YAML::Node nearest = frame["nearest"];
    EXPECT_NEAR(nearest["clearance"].as<double>(), least, 1e-6);
    EXPECT_EQ(nearest["body"].as<std::string>(), body);
    // The two witness points are the clearance apart.
    Eigen::Vector3d a, b;
    for (int k = 0; k < 3; ++k) {
      a[k] = nearest["on_body"][k].as<double>();
      b[k] = nearest["on_obstacle"][k].as<double>();
    }
    if (least > 0) {
      EXPECT_NEAR((a - b).norm(), least, 1e-5);
    }
    // The dense check's clearance at the same row agrees (it counts the self-collision pairs
    // too).
    ComputePairClearances(robot, data, scene.bodies, scene.self_pairs,
                          std::numeric_limits<double>::infinity(), &pairs);
    double least_overall = least;
    for (const PairClearance& pair : pairs) least_overall = std::min(least_overall, pair.distance);
    EXPECT_NEAR(result_->optimized_samples.clearance[frame["row"].as<size_t>()], least_overall,
                1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST_F(ViewerWriterTest, TheSceneHasTheRobotsBodiesAndTheObstacles) {
  const YAML::Node& scene = *scene_;
  EXPECT_EQ(scene["format"].as<std::string>(), "manipopt.scene/1");
  EXPECT_EQ(
      scene["obstacles"].size(),
      MakeCollisionScene(loaded_->spec, *loaded_->robot, *loaded_->geometry).obstacles.size());
  EXPECT_GE(scene["bodies"].size(),
            MakeCollisionScene(loaded_->spec, *loaded_->robot, *loaded_->geometry).bodies.size());
  EXPECT_EQ(scene["robot"]["manipulability_unit"].as<std::string>(), "m³");
  EXPECT_EQ(scene["robot"]["joints"].size(), 6u);
  EXPECT_GT(scene["initial"]["tip_path"].size(), 100u);
}

TEST_F(ViewerWriterTest, ViewerHtmlIsSelfContainedAndViewRewritesItTheSame) {
  const std::string page = Read(*out_ + "/viewer.html");
  EXPECT_THAT(page, HasSubstr("<script type=\"importmap\">{\"imports\":{\"three\":\"data:"));
  EXPECT_THAT(page, HasSubstr("id=\"manipopt-data\""));
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  std::filesystem::remove(*out_ + "/viewer.html");
  RewriteViewer(*out_);
  EXPECT_TRUE(Read(*out_ + "/viewer.html") == page);  // (not printed: 2 MB)
}

TEST(ViewerHtmlTest, TextThatWouldCloseAScriptElementIsEscaped) {
  std::ostringstream out;
  WriteViewerHtml("{\"format\":\"manipopt.scene/1\",\"name\":\"<!--<script></script><b>\"}", "{}",
                  "t,x\n0,</script>\n", out);
  const std::string page = out.str();
  size_t scripts = 0, closes = 0;
  for (size_t at = page.find("<script"); at != std::string::npos; at = page.find("<script", at + 1))
    ++scripts;
  for (size_t at = page.find("</script"); at != std::string::npos;
       at = page.find("</script", at + 1))
    ++closes;
  EXPECT_EQ(scripts, closes);
  EXPECT_THAT(page, HasSubstr("\\u003c!--\\u003cscript>\\u003c/script>\\u003cb>"));
  EXPECT_EQ(page.find("<!--<script"), std::string::npos);
}

TEST(ViewerHtmlTest, RewritingNamesTheFileThatIsMissingOrNotOurs) {
  const std::string dir = test::ScratchPath("viewer_bad");
  std::filesystem::create_directories(dir);
  try {
    RewriteViewer(dir);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir + "/scene.json");
  }
  std::ofstream(dir + "/scene.json") << "{\"format\":\"something else\"}\n";
  try {
    RewriteViewer(dir);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir + "/scene.json");
    EXPECT_EQ(e.key(), "format");
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/viewer.html"));
}

TEST(ViewerOutputTest, ALongPlanIsStridedToTheFrameCapAndViewerFalseWritesNoViewer) {
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml",
                  {"output.dt=0.002"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  ASSERT_GT(result.optimized_samples.times.size(), static_cast<size_t>(kMaxViewerFrames));
  std::ostringstream scene_text;
  WriteSceneJson(result, loaded.spec, *loaded.robot, *loaded.geometry, scene_text);
  const YAML::Node scene = YAML::Load(scene_text.str());
  EXPECT_LE(scene["frames"].size(), static_cast<size_t>(kMaxViewerFrames));
  EXPECT_EQ(scene["frames"][scene["frames"].size() - 1]["row"].as<size_t>(),
            result.optimized_samples.times.size() - 1);
  EXPECT_EQ(scene["obstacles"].size(), 0u);
  EXPECT_FALSE(scene["frames"][0]["nearest"]);

  const std::string dir = test::ScratchPath("viewer_off");
  ProblemSpec spec = loaded.spec;
  WriteOutputs(result, spec, *loaded.robot, *loaded.geometry, "t", dir);
  EXPECT_TRUE(std::filesystem::exists(dir + "/viewer.html"));
  spec.output.viewer = false;
  WriteOutputs(result, spec, *loaded.robot, *loaded.geometry, "t", dir);
  // No viewer of an earlier plan is left beside this plan's files.
  EXPECT_FALSE(std::filesystem::exists(dir + "/viewer.html"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/scene.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/trajectory.csv"));
}

// The planar arm with <visual> elements of every kind, one of them a mesh that is not there.
std::string PlanarArmWithVisuals(const std::string& folder) {
  std::filesystem::create_directories(folder);
  std::string urdf = Read(test::RobotPath("planar3"));
  const std::string mesh =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/example_arm_description/meshes/base.stl";
  auto visual = [](const std::string& geometry, const std::string& material = "") {
    return "<visual><origin xyz=\"0.25 0 0\" rpy=\"0 1.5707963 0\"/><geometry>" + geometry +
           "</geometry>" + material + "</visual>";
  };
  const std::pair<const char*, std::string> links[] = {
      {"<link name=\"base_link\"/>",
       visual("<mesh filename=\"" + mesh + "\" scale=\"0.5 0.5 0.5\"/>")},
      {"<link name=\"link1\"/>",
       visual("<cylinder radius=\"0.04\" length=\"0.5\"/>",
              "<material name=\"orange\"><color rgba=\"1 0.5 0 1\"/></material>")},
      {"<link name=\"link2\"/>", visual("<box size=\"0.05 0.05 0.5\"/>")},
      {"<link name=\"link3\"/>",
       visual("<sphere radius=\"0.05\"/>") + visual("<mesh filename=\"missing.stl\"/>")}};
  for (const auto& [empty, visuals] : links) {
    const std::string open(empty, std::strlen(empty) - 2);  // "<link name=\"...\""
    urdf.replace(urdf.find(empty), std::strlen(empty), open + ">" + visuals + "</link>");
  }
  const std::string path = folder + "/planar3_visuals.urdf";
  std::ofstream(path) << urdf;
  return path;
}

TEST(ViewerVisualsTest, TheUrdfsVisualsAreDrawnAndAMissingMeshIsANoteNotAnError) {
  const std::string folder = test::ScratchPath("visuals");
  const std::string urdf = PlanarArmWithVisuals(folder);
  const std::string config = folder + "/plan.yaml";
  std::ofstream(config)
      << "robot: {urdf: " << urdf << "}\n"
      << "trajectory: {duration: 2, support_states: 5}\n"
      << "start: {position: [0.3, 0.4, 0.5]}\ngoal: {position: [1.0, -0.4, 0.2]}\n"
      << "output: {dt: 0.1}\n";
  const LoadedProblem loaded = LoadProblem(config, {});
  const RobotGeometry& geometry = *loaded.geometry;
  ASSERT_EQ(geometry.links.size(), 5u);
  EXPECT_EQ(geometry.links[0].visuals.at(0).kind, LinkVisual::Kind::kMesh);
  EXPECT_EQ(geometry.links[1].visuals.at(0).kind, LinkVisual::Kind::kCylinder);
  EXPECT_EQ(geometry.links[1].visuals.at(0).rgba, Eigen::Vector4d(1, 0.5, 0, 1));
  EXPECT_EQ(geometry.links[3].visuals.size(), 1u);  // the sphere; the missing mesh is a note
  ASSERT_EQ(geometry.links[3].visuals_skipped.size(), 1u);
  EXPECT_THAT(geometry.links[3].visuals_skipped[0], HasSubstr("missing.stl"));
  // The mesh's vertices are in the link frame: the element's origin and scale applied.
  const TriangleMesh base = ReadMesh(std::string(MANIPOPT_SOURCE_DIR) +
                                     "/configs/robots/example_arm_description/meshes/base.stl");
  const Eigen::Vector3d first = geometry.links[0].visuals[0].mesh->vertices[0];
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  origin.translation().x() = 0.25;
  origin.linear() = Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((first - origin * (0.5 * base.vertices[0])).norm(), 1e-9);

  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  std::ostringstream text;
  WriteSceneJson(result, loaded.spec, *loaded.robot, *loaded.geometry, text);
  const YAML::Node scene = YAML::Load(text.str());
  ASSERT_EQ(scene["visuals"].size(), 4u);
  EXPECT_EQ(scene["visuals"][0]["shape"].as<std::string>(), "mesh");
  EXPECT_EQ(scene["visuals"][0]["triangles"].size(), 3 * base.triangles.size());
  EXPECT_EQ(scene["visuals"][1]["shape"].as<std::string>(), "cylinder");
  EXPECT_EQ(scene["visuals"][1]["rgba"].size(), 4u);
  EXPECT_FALSE(scene["visuals"][2]["rgba"]);
  ASSERT_EQ(scene["notes"].size(), 1u);
  EXPECT_THAT(scene["notes"][0].as<std::string>(),
              HasSubstr("not drawn: <visual> mesh 'missing.stl'"));

  // Without the viewer the visuals are not loaded at all.
  const LoadedProblem plain = LoadProblem(config, {"output.viewer=false"});
  EXPECT_TRUE(plain.geometry->links[0].visuals.empty());
  EXPECT_TRUE(plain.geometry->links[3].visuals_skipped.empty());
}

TEST(ViewerVisualsTest, VisualMeshesBeyondTheTriangleBudgetAreLeftOutAndSaidSo) {
  const std::string urdf = PlanarArmWithVisuals(test::ScratchPath("budget"));
  GeometryOptions options;
  options.load_visuals = true;
  options.max_visual_triangles = 10;
  const RobotModel robot = RobotModel::FromUrdfFile(urdf);
  const RobotGeometry geometry = RobotGeometry::FromUrdfFile(robot, urdf, options);
  EXPECT_TRUE(geometry.links[0].visuals.empty());
  ASSERT_EQ(geometry.links[0].visuals_skipped.size(), 1u);
  EXPECT_THAT(geometry.links[0].visuals_skipped[0], HasSubstr("budget of 10 triangles"));
  EXPECT_EQ(geometry.links[1].visuals.size(), 1u);  // primitives cost nothing
}

}  // namespace
}  // namespace manipopt
