// `manipopt inspect`: kinematics and manipulability of given configurations, as a side-by-side
// table (one column per configuration) or as JSON Lines.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inspection.h>
#include <manipopt/kinematics/self_collision.h>
#include <manipopt/solver/cli/arguments.h>
#include <manipopt/solver/cli/commands.h>
#include <manipopt/solver/io/inspection_json.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt::cli {

const char* const kInspectUsage =
    "usage: manipopt inspect --robot URDF [--base LINK] [--tip LINK]\n"
    "                        (--q \"v1,v2,...\" | --q-file FILE) [--json]\n"
    "                        [--collision [--obstacles CONFIG.yaml]] [--package-path DIR]...\n"
    "  Prints the tip pose, manipulability indices (all, translational, rotational rows),\n"
    "  singular values, inverse condition number, whether q is within limits, and the joint\n"
    "  speed needed for a 1 cm/s tip motion along x, y and z (||J+ xdot||inf).\n"
    "  --q-file: one configuration per non-empty line ('#' starts a comment), values separated\n"
    "  by commas or spaces. --json: one JSON object per configuration, in input order.\n"
    "  --collision: also lists the robot's collision bodies (the URDF's, or the config's\n"
    "  collision.bodies) and, with --obstacles, the signed distance [m] of each body to each\n"
    "  obstacle of that config at each q (negative in penetration), and the link pairs\n"
    "  checked for self-collision (that config's, else the sampled pairs checked among\n"
    "  obstacles by default; JSON: self_collision_pairs). The URDF's collision\n"
    "  meshes are read and fitted (package:// through --package-path, ROS_PACKAGE_PATH and\n"
    "  AMENT_PREFIX_PATH); the listing shows each link's meshes, fitted bodies and their fit.\n";

namespace {

struct Configuration {
  Eigen::VectorXd q;
  int line = 0;  // in the q file, 0 for --q
};

std::vector<Configuration> ReadConfigurations(const Arguments& args, int n) {
  std::vector<Configuration> configurations;
  auto check_count = [n](const Eigen::VectorXd& q, const std::string& file, const std::string& key,
                         int line) {
    if (q.size() != n) {
      throw Error(
          "expected " + std::to_string(n) + " joint values, got " + std::to_string(q.size()), file,
          key, line);
    }
  };
  if (args.Has("--q")) {
    Configuration c{ParseNumberList(args.Get("--q"), "", "--q"), 0};
    check_count(c.q, "", "--q", 0);
    configurations.push_back(c);
    return configurations;
  }
  const std::string path = args.Get("--q-file");
  std::string text;
  try {
    text = ReadTextFile(path, "--q-file");  // a regular file only: /dev/zero or a FIFO never ends
  } catch (const Error& e) {
    throw Error(e.message(), path, "--q-file", e.line());
  }
  std::istringstream in(text);
  std::string row;
  for (int line = 1; std::getline(in, row); ++line) {
    const size_t comment = row.find('#');
    if (comment != std::string::npos) row.resize(comment);
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    Configuration c{ParseNumberList(row, path, "", line), line};
    check_count(c.q, path, "", line);
    configurations.push_back(c);
  }
  if (configurations.empty()) throw Error("holds no configuration", path, "--q-file");
  return configurations;
}

std::string Number(double value) {
  if (std::isinf(value)) return value > 0 ? "impossible" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

// The bodies (and obstacles) `--collision` reports on, and the distance of every pair at q.
struct CollisionView {
  CollisionScene scene;
  // The URDF <collision> elements that gave no body: (link, why).
  std::vector<std::pair<std::string, std::string>> skipped;
  // distances[c][b * obstacles + o] for configuration c.
  std::vector<std::vector<double>> distances;
  // The link pairs checked for self-collision: the config's (with --obstacles), else those the
  // default would check among obstacles.
  std::vector<std::pair<std::string, std::string>> self_pairs;
  bool from_config = false;  // --obstacles gave the problem the pairs belong to
  RobotGeometry geometry;    // the URDF's, read for --collision
};

// The links of the scene's self-collision body pairs, each link pair once.
std::vector<std::pair<std::string, std::string>> SelfPairLinks(const RobotModel& model,
                                                               const CollisionScene& scene) {
  std::vector<std::pair<std::string, std::string>> links;
  for (const auto& [a, b] : scene.self_pairs) {
    const std::pair<std::string, std::string> pair(model.links()[scene.bodies[a].link].name,
                                                   model.links()[scene.bodies[b].link].name);
    if (std::find(links.begin(), links.end(), pair) == links.end()) links.push_back(pair);
  }
  return links;
}

CollisionView ViewCollisions(const Arguments& args, const std::vector<std::string>& package_paths,
                             const RobotModel& model, const RobotGeometry& urdf_geometry,
                             const std::vector<Configuration>& configurations) {
  CollisionView view;
  view.geometry = urdf_geometry;
  if (args.Has("--obstacles")) {
    const LoadedProblem loaded = LoadProblem(args.Get("--obstacles"), {}, package_paths);
    for (const CollisionBodySpec& b : loaded.spec.collision.bodies) {
      if (model.LinkIndex(b.link) < 0) {
        throw Error("collision body link '" + b.link + "' is not on the --robot chain",
                    args.Get("--obstacles"), "collision.bodies");
      }
    }
    view.scene = MakeCollisionScene(loaded.spec, model, urdf_geometry);
    view.self_pairs = SelfPairLinks(model, view.scene);
    view.from_config = true;
    const std::vector<std::string>& ignored = loaded.spec.collision.ignore_links;
    for (size_t l = 0; l < model.links().size(); ++l) {
      const Link& link = model.links()[l];
      const LinkGeometry& geometry = urdf_geometry.links[l];
      if (!loaded.spec.collision.bodies.empty()) {
        if (!geometry.collisions.empty() || !geometry.skipped.empty()) {
          view.skipped.emplace_back(link.name,
                                    "the URDF's collision geometry is replaced by "
                                    "the config's collision.bodies");
        }
      } else if (std::find(ignored.begin(), ignored.end(), link.name) != ignored.end()) {
        view.skipped.emplace_back(link.name, "left out by the config's collision.ignore_links");
      } else {
        for (const std::string& why : geometry.skipped) view.skipped.emplace_back(link.name, why);
      }
    }
    if (loaded.spec.collision.bodies.empty()) {
      // Also the bodies of links fixed to the base, which planning leaves out: all are listed.
      view.scene.bodies = BodiesFromUrdf(model, urdf_geometry, ignored, /*fixed_to_base=*/true);
    }
  } else {
    for (const auto& [a, b] : SampledSelfPairs(model, urdf_geometry)) {
      view.self_pairs.emplace_back(model.links()[a].name, model.links()[b].name);
    }
    view.scene.bodies = BodiesFromUrdf(model, urdf_geometry, {}, /*fixed_to_base=*/true);
    for (size_t l = 0; l < model.links().size(); ++l) {
      for (const std::string& why : urdf_geometry.links[l].skipped) {
        view.skipped.emplace_back(model.links()[l].name, why);
      }
    }
  }
  KinematicsData data(model);
  for (const Configuration& c : configurations) {
    ComputeForwardKinematics(model, c.q, &data);
    std::vector<double> d;
    for (const RobotBody& body : view.scene.bodies) {
      const Eigen::Isometry3d pose = BodyPose(model, data, body);
      for (const Obstacle& o : view.scene.obstacles) {
        d.push_back(ComputeSignedDistance(body.geometry, pose, o.geometry, o.pose).distance);
      }
    }
    view.distances.push_back(d);
  }
  return view;
}

std::string Describe(const RobotBody& body, const RobotModel& model) {
  const Shape& s = body.geometry.shape;
  const Eigen::Vector3d at = body.origin.translation();
  char text[200];
  std::snprintf(text, sizeof(text), "%s on %s, r %.4g m at (%.4g, %.4g, %.4g)", ToString(s.kind),
                model.links()[body.link].name.c_str(), s.radius, at.x(), at.y(), at.z());
  std::string out = text;
  if (s.kind == Shape::Kind::kCapsule) out += ", length " + Number(s.length) + " m";
  return out;
}

void PrintTable(const RobotModel& model, const std::vector<Inspection>& results,
                const CollisionView* collision) {
  constexpr int kLabelWidth = 38;
  constexpr int kColumnWidth = 15;
  std::printf("robot %s: %s -> %s, %d joints\n\n", model.name().c_str(), model.base_link().c_str(),
              model.tip_link().c_str(), model.num_joints());
  auto row = [&](const std::string& label, auto cell) {
    std::printf("%-*s", kLabelWidth, label.c_str());
    for (size_t c = 0; c < results.size(); ++c) {
      std::printf("%*s", kColumnWidth, cell(results[c]).c_str());
    }
    std::printf("\n");
  };
  row("", [&, c = 0](const Inspection&) mutable { return "q" + std::to_string(++c); });
  for (int j = 0; j < model.num_joints(); ++j) {
    const bool revolute = model.joints()[j].is_revolute();
    row("  " + model.joints()[j].name + (revolute ? " [rad]" : " [m]"),
        [j](const Inspection& r) { return Number(r.q[j]); });
  }
  row("within limits",
      [](const Inspection& r) { return std::string(r.within_limits ? "yes" : "NO"); });
  const char* axes = "xyz";
  for (int i = 0; i < 3; ++i) {
    row(std::string("tip position ") + axes[i] + " [m]",
        [i](const Inspection& r) { return Number(r.tip_position[i]); });
  }
  const char* quaternion = "xyzw";
  for (int i = 0; i < 4; ++i) {
    row(std::string("tip quaternion ") + quaternion[i],
        [i](const Inspection& r) { return Number(r.tip_orientation.coeffs()[i]); });
  }
  row("manipulability (all rows)",
      [](const Inspection& r) { return Number(r.manipulability_all); });
  row("manipulability (translational)",
      [](const Inspection& r) { return Number(r.manipulability_translational); });
  row("manipulability (rotational)",
      [](const Inspection& r) { return Number(r.manipulability_rotational); });
  const int num_sigma = static_cast<int>(results.front().singular_values.size());
  for (int i = 0; i < num_sigma; ++i) {
    row("singular value " + std::to_string(i + 1),
        [i](const Inspection& r) { return Number(r.singular_values[i]); });
  }
  row("inverse condition (sigma_min/max)",
      [](const Inspection& r) { return Number(r.inverse_condition); });
  for (int i = 0; i < 3; ++i) {
    row(std::string("joint speed for 1 cm/s along ") + axes[i] + " [rad/s]",
        [i](const Inspection& r) { return Number(r.joint_speed_for_1cm_per_s[i]); });
  }
  if (!collision) return;
  const CollisionScene& scene = collision->scene;
  std::printf("\ncollision bodies (%zu):\n", scene.bodies.size());
  for (const RobotBody& body : scene.bodies) {
    std::printf("  %-20s %s\n", body.name.c_str(), Describe(body, model).c_str());
  }
  bool any_mesh = false;
  for (size_t l = 0; l < model.links().size(); ++l) {
    const LinkGeometry& geometry = collision->geometry.links[l];
    if (geometry.meshes.empty()) continue;
    if (!any_mesh) std::printf("\ncollision meshes and the bodies fitted to them:\n");
    any_mesh = true;
    const BodyFit& fit = geometry.fit;
    std::printf(
        "  %-20s %zu bodies; vertices outside them: %s m at most; volume %.4g m3 "
        "against the %s's %.4g m3 (x%.2f)\n",
        model.links()[l].name.c_str(), fit.bodies.size(), Number(fit.max_outside).c_str(),
        fit.bodies_volume, fit.mesh_closed ? "mesh" : "mesh hull", fit.mesh_volume,
        fit.volume_ratio());
    for (const LinkMesh& mesh : geometry.meshes) {
      std::printf("  %-20s   %s (%zu vertices, %zu triangles) at %s\n", "", mesh.uri.c_str(),
                  mesh.mesh->vertices.size(), mesh.mesh->triangles.size(), mesh.path.c_str());
    }
  }
  std::printf("\nself-collision pairs checked (%zu link pairs%s):\n", collision->self_pairs.size(),
              collision->from_config ? "" : "; among obstacles, by default");
  for (const auto& [a, b] : collision->self_pairs) std::printf("  %s - %s\n", a.c_str(), b.c_str());
  if (!collision->skipped.empty()) {
    std::printf("\nskipped collision geometry (%zu), not checked:\n", collision->skipped.size());
    for (const auto& [link, why] : collision->skipped) {
      std::printf("  %-20s %s\n", link.c_str(), why.c_str());
    }
  }
  if (scene.obstacles.empty()) return;
  std::printf("\nsigned distance [m]\n");
  const size_t obstacles = scene.obstacles.size();
  for (size_t b = 0; b < scene.bodies.size(); ++b) {
    for (size_t o = 0; o < obstacles; ++o) {
      const std::string label = "  " + scene.bodies[b].name + " - " + scene.obstacles[o].name;
      row(label, [&, c = 0](const Inspection&) mutable {
        return Number(collision->distances[c++][b * obstacles + o]);
      });
    }
  }
}

void PrintJson(const Inspection& r, const RobotModel& model, const CollisionView* view,
               size_t index) {
  std::ostringstream out;
  if (view) {
    const CollisionInspection collision{view->scene, view->skipped, view->distances[index],
                                        view->self_pairs, &view->geometry};
    WriteInspectionJson(r, model, &collision, out);
  } else {
    WriteInspectionJson(r, model, nullptr, out);
  }
  std::cout << out.str() << '\n';
}

}  // namespace

int RunInspect(const std::vector<std::string>& argv) {
  std::vector<std::string> rest = argv;
  const std::vector<std::string> package_paths = PackagePaths(&rest);
  const Arguments args(rest, {"--robot", "--base", "--tip", "--q", "--q-file", "--obstacles"},
                       {"--json", "--help", "--collision"});
  if (args.Has("--help")) {
    std::cout << kInspectUsage;
    return 0;
  }
  if (!args.positional().empty()) throw Error("unexpected argument '" + args.positional()[0] + "'");
  if (!args.Has("--robot")) throw Error("is required", "", "--robot");
  if (args.Has("--q") == args.Has("--q-file")) throw Error("give exactly one of --q and --q-file");
  const RobotModel model =
      RobotModel::FromUrdfFile(args.Get("--robot"), args.Get("--base"), args.Get("--tip"));
  if (args.Has("--obstacles") && !args.Has("--collision")) {
    throw Error("needs --collision", "", "--obstacles");
  }
  const std::vector<Configuration> configurations = ReadConfigurations(args, model.num_joints());
  std::vector<Inspection> results;
  for (const Configuration& c : configurations) results.push_back(Inspect(model, c.q));
  std::unique_ptr<CollisionView> collision;
  if (args.Has("--collision")) {
    GeometryOptions options;
    options.packages.package_paths = package_paths;
    const RobotGeometry geometry = RobotGeometry::FromUrdfFile(model, args.Get("--robot"), options);
    collision = std::make_unique<CollisionView>(
        ViewCollisions(args, package_paths, model, geometry, configurations));
  }
  if (args.Has("--json")) {
    for (size_t i = 0; i < results.size(); ++i) PrintJson(results[i], model, collision.get(), i);
  } else {
    PrintTable(model, results, collision.get());
  }
  return 0;
}

}  // namespace manipopt::cli
