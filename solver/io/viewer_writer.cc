// The viewer's scene.json and viewer.html.
#include <manipopt/solver/io/viewer_writer.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/io/file_output.h>
#include <manipopt/solver/io/json_writer.h>
#include <manipopt/solver/io/viewer_assets.h>

namespace manipopt {
namespace {

constexpr const char* kSceneFormat = "manipopt.scene/1";

// Seven significant digits (0.1 µm at a metre): the page draws pixels, and scene.json stays a
// third the size of shortest round-trip text.
double Rounded(double value) {
  if (!std::isfinite(value)) return value;
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.7g", value);
  return std::strtod(buffer, nullptr);
}

void Numbers(JsonWriter& json, std::initializer_list<double> values) {
  json.BeginArray();
  for (double v : values) json.Value(Rounded(v));
  json.EndArray();
}

// [x, y, z, qx, qy, qz, qw]
void Pose(JsonWriter& json, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  Numbers(json, {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
}

// A triangle mesh as flat "vertices" (x, y, z, ...) and "triangles" (i, j, k, ...) arrays.
void Triangles(JsonWriter& json, const std::vector<Eigen::Vector3d>& vertices,
               const std::vector<std::array<int, 3>>& triangles) {
  json.Key("vertices").BeginArray();
  for (const Eigen::Vector3d& v : vertices) {
    for (int k = 0; k < 3; ++k) json.Value(Rounded(v[k]));
  }
  json.EndArray().Key("triangles").BeginArray();
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) json.Value(t[k]);
  }
  json.EndArray();
}

void ShapeFields(JsonWriter& json, const Shape& shape) {
  json.Key("shape").Value(ToString(shape.kind));
  switch (shape.kind) {
    case Shape::Kind::kSphere:
      json.Key("radius").Value(Rounded(shape.radius));
      break;
    case Shape::Kind::kBox:
      json.Key("size");
      Numbers(json, {shape.size.x(), shape.size.y(), shape.size.z()});
      break;
    case Shape::Kind::kCylinder:
    case Shape::Kind::kCapsule:
      json.Key("radius").Value(Rounded(shape.radius)).Key("length").Value(Rounded(shape.length));
      break;
    case Shape::Kind::kConvex:
      Triangles(json, shape.convex->vertices, shape.convex->triangles);
      break;
  }
}

// The rows of trajectory.csv the frames take: every stride-th and the last.
std::vector<int> FrameRows(int rows) {
  std::vector<int> picked;
  if (rows <= 0) return picked;
  const int stride = std::max(1, (rows + kMaxViewerFrames - 2) / (kMaxViewerFrames - 1));
  for (int r = 0; r < rows; r += stride) picked.push_back(r);
  if (picked.back() != rows - 1) picked.push_back(rows - 1);
  return picked;
}

// The tip at the frames' stride of `samples` (the initial trajectory's).
void WriteTipPath(JsonWriter& json, const RobotModel& robot, const DenseSamples& samples,
                  KinematicsData* data) {
  json.BeginArray();
  for (int r : FrameRows(static_cast<int>(samples.times.size()))) {
    ComputeForwardKinematics(robot, samples.positions[r], data);
    const Eigen::Vector3d p = data->tip_pose.translation();
    Numbers(json, {p.x(), p.y(), p.z()});
  }
  json.EndArray();
}

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(v >> shift) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// JSON text safe inside a <script> element: a '<' can only stand inside a JSON string, where
// "\u003c" reads back the same, so no "</script" or "<!--" of a user's name reaches the HTML
// parser.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string WithoutTrailingSpace(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

void Replace(std::string* page, const std::string& marker, const std::string& text) {
  const size_t at = page->find(marker);
  if (at == std::string::npos) throw std::logic_error("viewer template lacks " + marker);
  page->replace(at, marker.size(), text);
}

// The robot: its names, speed limits and the manipulability index's unit.
void WriteRobot(JsonWriter& json, const ProblemSpec& spec, const RobotModel& robot) {
  const int n = robot.num_joints();
  json.Key("robot").BeginObject().Key("name").Value(robot.name());
  json.Key("joints").BeginArray();
  for (const Joint& joint : robot.joints()) json.Value(joint.name);
  json.EndArray().Key("links").BeginArray();
  for (const Link& link : robot.links()) json.Value(link.name);
  json.EndArray().Key("max_velocity").BeginArray();
  for (int j = 0; j < n; ++j) json.Value(Rounded(spec.MaxVelocity(robot, j)));
  json.EndArray()
      .Key("manipulability_unit")
      .Value(ManipulabilityUnit(robot, spec.manipulability.rows));
  json.EndObject();
}

// The robot's bodies as drawn.
void WriteBodies(JsonWriter& json, const std::vector<RobotBody>& drawn) {
  json.Key("bodies").BeginArray();
  for (const RobotBody& body : drawn) {
    json.BeginObject().Key("name").Value(body.name).Key("link").Value(body.link);
    ShapeFields(json, body.geometry.shape);
    json.Key("origin");
    Pose(json, body.origin);
    json.EndObject();
  }
  json.EndArray();
}

// The URDF's <visual> elements, where they were loaded; the page draws a link from them if it
// has any, else from its bodies; and what the page should tell its reader it could not draw.
void WriteVisuals(JsonWriter& json, const RobotGeometry& geometry) {
  json.Key("visuals").BeginArray();
  for (int l = 0; l < static_cast<int>(geometry.links.size()); ++l) {
    for (const LinkVisual& visual : geometry.links[l].visuals) {
      json.BeginObject().Key("link").Value(l);
      switch (visual.kind) {
        case LinkVisual::Kind::kBox:
          json.Key("shape").Value("box").Key("size");
          Numbers(json, {visual.size.x(), visual.size.y(), visual.size.z()});
          break;
        case LinkVisual::Kind::kCylinder:
          json.Key("shape").Value("cylinder").Key("radius").Value(Rounded(visual.radius));
          json.Key("length").Value(Rounded(visual.length));
          break;
        case LinkVisual::Kind::kSphere:
          json.Key("shape").Value("sphere").Key("radius").Value(Rounded(visual.radius));
          break;
        case LinkVisual::Kind::kMesh:
          json.Key("shape").Value("mesh");
          Triangles(json, visual.mesh->vertices, visual.mesh->triangles);
          break;
      }
      json.Key("origin");
      Pose(json, visual.origin);
      if (visual.rgba.minCoeff() >= 0.0) json.Key("rgba").Array(visual.rgba);
      json.EndObject();
    }
  }
  json.EndArray();
  json.Key("notes").BeginArray();
  for (const LinkGeometry& link : geometry.links) {
    for (const std::string& why : link.visuals_skipped) json.Value("not drawn: " + why);
  }
  json.EndArray();
}

// The translational manipulability ellipsoid: J_v J_vᵀ = U diag(σ²) Uᵀ, semi-axes σ_i (J_v's
// singular values) along U's columns, largest first.
void WriteEllipsoid(JsonWriter& json, const KinematicsData& data) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> gram(data.jacobian.topRows<3>() *
                                                            data.jacobian.topRows<3>().transpose());
  const Eigen::Vector3d sigma = gram.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
  Eigen::Matrix3d axes = gram.eigenvectors().rowwise().reverse();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Eigen::Quaterniond orientation(axes);
  json.Key("ellipsoid");
  Numbers(json, {sigma.x(), sigma.y(), sigma.z(), orientation.x(), orientation.y(), orientation.z(),
                 orientation.w()});
}

// The body nearest an obstacle at this frame, with the witness points on both.
void WriteNearest(JsonWriter& json, const RobotModel& robot, const KinematicsData& data,
                  const CollisionScene& scene, const ObstacleTree* tree,
                  std::vector<BodyClearance>* clearances_out) {
  std::vector<BodyClearance>& clearances = *clearances_out;
  ComputeClearances(robot, data, scene.bodies, scene.obstacles,
                    std::numeric_limits<double>::infinity(), &clearances, tree);
  int nearest = -1;
  for (int b = 0; b < static_cast<int>(clearances.size()); ++b) {
    if (nearest < 0 || clearances[b].distance < clearances[nearest].distance) nearest = b;
  }
  const BodyClearance& c = clearances[nearest];
  if (std::isfinite(c.distance)) {
    // The witness is on the body's core: its surface and the obstacle lie along −direction.
    const RobotBody& body = scene.bodies[nearest];
    const double radius = body.geometry.shape.radius;
    const Eigen::Vector3d on_body = c.point - radius * c.direction;
    const Eigen::Vector3d on_obstacle = c.point - (radius + c.distance) * c.direction;
    json.Key("nearest").BeginObject().Key("body").Value(body.name);
    json.Key("link").Value(body.link).Key("obstacle").Value(scene.obstacles[c.obstacle].name);
    json.Key("clearance").Value(Rounded(c.distance)).Key("on_body");
    Numbers(json, {on_body.x(), on_body.y(), on_body.z()});
    json.Key("on_obstacle");
    Numbers(json, {on_obstacle.x(), on_obstacle.y(), on_obstacle.z()});
    json.EndObject();
  }
}

}  // namespace

void WriteSceneJson(const PlanResult& result, const ProblemSpec& spec, const RobotModel& robot,
                    const RobotGeometry& geometry, std::ostream& out) {
  const CollisionScene scene = MakeCollisionScene(spec, robot, geometry);
  // The robot's bodies as drawn: the config's, else every body the URDF gives, the links fixed
  // to the base included (drawn, though their clearance is never checked).
  const std::vector<RobotBody> drawn =
      spec.collision.bodies.empty() ? BodiesFromUrdf(robot, geometry, {}, /*fixed_to_base=*/true)
                                    : scene.bodies;
  const DenseSamples& samples = result.optimized_samples;
  const int n = robot.num_joints();
  KinematicsData data(robot);

  JsonWriter json(out);
  json.BeginObject().Key("format").Value(kSceneFormat);
  WriteRobot(json, spec, robot);
  WriteBodies(json, drawn);
  WriteVisuals(json, geometry);

  json.Key("obstacles").BeginArray();
  for (const Obstacle& obstacle : scene.obstacles) {
    json.BeginObject().Key("name").Value(obstacle.name);
    ShapeFields(json, obstacle.geometry.shape);
    json.Key("pose");
    Pose(json, obstacle.pose);
    json.EndObject();
  }
  json.EndArray();

  // The frames: rows of trajectory.csv, with everything the page draws at that time.
  const bool obstacles = !scene.obstacles.empty() && !scene.bodies.empty();
  const ObstacleTree* tree = obstacles ? CurrentTree(scene) : nullptr;
  std::vector<BodyClearance> clearances;
  const std::vector<int> rows = FrameRows(static_cast<int>(samples.times.size()));
  json.Key("frames").BeginArray();
  for (int r : rows) {
    ComputeForwardKinematics(robot, samples.positions[r], &data);
    json.BeginObject().Key("row").Value(r).Key("t").Value(Rounded(samples.times[r]));
    json.Key("q").BeginArray();
    for (int j = 0; j < n; ++j) json.Value(samples.positions[r][j]);  // as trajectory.csv
    json.EndArray().Key("links").BeginArray();
    for (int l = 0; l < static_cast<int>(robot.links().size()); ++l) {
      Pose(json, LinkPose(robot, data, l));
    }
    json.EndArray();
    const Eigen::Vector3d tip = data.tip_pose.translation();
    json.Key("tip");
    Numbers(json, {tip.x(), tip.y(), tip.z()});
    WriteEllipsoid(json, data);
    if (obstacles) WriteNearest(json, robot, data, scene, tree, &clearances);
    json.EndObject();
  }
  json.EndArray();

  // The initial trajectory, which trajectory.csv does not hold.
  json.Key("initial").BeginObject().Key("t").BeginArray();
  for (double t : result.initial_samples.times) json.Value(Rounded(t));
  json.EndArray().Key("manipulability").BeginArray();
  for (double m : result.initial_samples.manipulability) json.Value(Rounded(m));
  json.EndArray().Key("tip_path");
  WriteTipPath(json, robot, result.initial_samples, &data);
  json.EndObject();  // (the optimised tip path is the frames' tips)
  json.EndObject();
  out << '\n';
}

void WriteViewerHtml(const std::string& scene_json, const std::string& report_json,
                     const std::string& trajectory_csv, std::ostream& out) {
  std::string page = viewer_assets::PageTemplate();
  Replace(&page, "<!--manipopt:three-->",
          "<script type=\"importmap\">{\"imports\":{\"three\":\"data:text/javascript;base64," +
              Base64(viewer_assets::ThreeModule()) + "\"}}</script>");
  Replace(&page, "<!--manipopt:data-->",
          "<script type=\"application/json\" id=\"manipopt-data\">{\"scene\":" +
              ScriptSafe(WithoutTrailingSpace(scene_json)) +
              ",\"report\":" + ScriptSafe(WithoutTrailingSpace(report_json)) +
              ",\"trajectory_csv\":" + ScriptSafe(JsonWriter::Quote(trajectory_csv)) +
              "}</script>");
  std::string script = viewer_assets::PageScript();
  Replace(&page, "<!--manipopt:script-->", "<script type=\"module\">\n" + script + "</script>");
  out << page;
}

void RewriteViewer(const std::string& directory) {
  const std::string scene_path = directory + "/scene.json";
  const std::string report_path = directory + "/report.json";
  const std::string csv_path = directory + "/trajectory.csv";
  const std::string scene = WithoutTrailingSpace(ReadTextFile(scene_path, "scene"));
  const std::string prefix = std::string("{\"format\":\"") + kSceneFormat + "\"";
  if (scene.compare(0, prefix.size(), prefix) != 0 || scene.back() != '}') {
    throw Error(std::string("not a scene.json of manipopt solve (") + kSceneFormat + ")",
                scene_path, "format", 1);
  }
  const std::string report = WithoutTrailingSpace(ReadTextFile(report_path, "report"));
  if (report.empty() || report.front() != '{' || report.back() != '}') {
    throw Error("not a report.json of manipopt solve", report_path, "", 1);
  }
  const std::string csv = ReadTextFile(csv_path, "trajectory");
  if (csv.compare(0, 2, "t,") != 0) {
    throw Error("not a trajectory.csv of manipopt solve (its header starts with t,)", csv_path, "",
                1);
  }
  WriteFileAtomically(directory + "/viewer.html",
                      [&](std::ostream& o) { WriteViewerHtml(scene, report, csv, o); });
}

}  // namespace manipopt
