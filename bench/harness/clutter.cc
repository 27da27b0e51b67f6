// The clutter benchmark: scene generator, runs and table (clutter.h).
#include "harness/clutter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxDraws = 200;
constexpr double kGoalClearance = 0.01;  // the IK goal's least clearance to keep a draw [m]

// Each robot as a user would set it up: its tool frame, a ready pose, and how far the
// furniture sits from its base relative to the Panda's (`scale`; the objects keep their size).
struct RobotSetup {
  std::string name, urdf, tip, ready;
  double scale = 1.0;
};

RobotSetup Setup(const std::string& robot) {
  const std::string dir = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/";
  if (robot == "panda") {
    return {robot, dir + "panda.urdf", "panda_hand_tcp", "[0, -0.785, 0, -2.356, 0, 1.571, 0.785]",
            1.0};
  }
  if (robot == "ur10") {
    return {robot, dir + "ur10.urdf", "tool0", "[0, -2.0, 2.0, -1.571, -1.571, 0]", 1.45};
  }
  if (robot == "iiwa14") {
    return {robot, dir + "iiwa14.urdf", "iiwa_link_ee", "[0, -0.3, 0, -2.0, 0, 1.0, 0]", 1.0};
  }
  throw Error("unknown robot '" + robot + "' (panda, ur10, iiwa14)", "", "--robots");
}

// Uniform on [a, b) from the generator's top 53 bits: the same on every platform.
double Uniform(std::mt19937_64* rng, double a, double b) {
  return a + (b - a) * static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
}

// Scene numbers to 6 digits; configurations to 17, so that one at a joint limit reads back
// exactly there (not rounded past it).
std::string Num(double v, int digits = 6) {
  std::ostringstream out;
  out.precision(digits);
  out << (std::abs(v) < 1e-12 ? 0.0 : v);
  return out.str();
}

// A scene in the furniture's frame (x into it from its open front, y across, z up from the
// table or floor plane at the robot base's height), then placed in front of the robot.
class Scene {
 public:
  void Box(const std::string& name, double sx, double sy, double sz, double x, double y, double z) {
    items_.push_back({name, "box", {sx, sy, sz}, 0, 0, {x, y, z}});
  }
  void Cylinder(const std::string& name, double radius, double length, double x, double y, double z,
                bool across = false) {
    items_.push_back({name, across ? "bar" : "cylinder", {}, radius, length, {x, y, z}});
  }
  // The obstacles as YAML, the frame turned by `yaw` about the base and `front` ahead of it.
  std::string Yaml(double front, double yaw) const {
    std::ostringstream out;
    out << "obstacles:\n";
    for (const Item& item : items_) {
      const Eigen::Vector3d p = Place(item.position, front, yaw);
      out << "  - {name: " << item.name << ", shape: " << (item.kind == "box" ? "box" : "cylinder");
      if (item.kind == "box") {
        out << ", size: [" << Num(item.size[0]) << ", " << Num(item.size[1]) << ", "
            << Num(item.size[2]) << "]";
      } else {
        out << ", radius: " << Num(item.radius) << ", length: " << Num(item.length);
      }
      out << ", position: [" << Num(p.x()) << ", " << Num(p.y()) << ", " << Num(p.z())
          << "], rpy: [" << (item.kind == "bar" ? Num(kPi / 2) : "0") << ", 0, " << Num(yaw)
          << "]}\n";
    }
    return out.str();
  }
  static Eigen::Vector3d Place(const Eigen::Vector3d& local, double front, double yaw) {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
           (local + Eigen::Vector3d(front, 0.0, 0.0));
  }

 private:
  struct Item {
    std::string name, kind;
    std::array<double, 3> size;
    double radius, length;
    Eigen::Vector3d position;
  };
  std::vector<Item> items_;
};

// The goal in the furniture's frame: the tool's position and whether it approaches along +x
// (into a shelf) or from above.
struct Approach {
  Eigen::Vector3d position;
  bool from_above = false;
};

// Objects (boxes or cans) of footprint radius `r` at (x, y), kept apart from each other.
struct Footprint {
  double x, y, r;
};
bool Overlaps(const std::vector<Footprint>& placed, const Footprint& f, double gap) {
  for (const Footprint& p : placed) {
    if (std::hypot(p.x - f.x, p.y - f.y) < p.r + f.r + gap) return true;
  }
  return false;
}

// Cans or boxes on a surface at height z in x ∈ [x0, x1], |y| ≤ half_width, besides the target;
// none in the corridor the tool takes to the target (along +x, or from above).
void Clutter(Scene* scene, std::mt19937_64* rng, const Footprint& target, double z, double x0,
             double x1, double half_width, bool from_above, int count) {
  std::vector<Footprint> placed = {target};
  for (int k = 0, tries = 0; k < count && tries < 100; ++tries) {
    const bool can = Uniform(rng, 0, 1) < 0.5;
    const double r = can ? Uniform(rng, 0.02, 0.04) : Uniform(rng, 0.02, 0.035);
    const double h = Uniform(rng, 0.06, 0.2);
    const Footprint f{Uniform(rng, x0 + r, x1 - r), Uniform(rng, -half_width + r, half_width - r),
                      r};
    const bool in_corridor =
        from_above ? std::hypot(f.x - target.x, f.y - target.y) < f.r + target.r + 0.1
                   : (std::abs(f.y - target.y) < f.r + 0.11 && f.x < target.x + target.r + f.r);
    if (in_corridor || Overlaps(placed, f, 0.01)) continue;
    placed.push_back(f);
    const std::string name = "object_" + std::to_string(++k);
    if (can) {
      scene->Cylinder(name, r, h, f.x, f.y, z + 0.5 * h);
    } else {
      scene->Box(name, 1.4 * r, 1.4 * r, h, f.x, f.y, z + 0.5 * h);
    }
  }
}

// The target object, named "target", and the approach to it: the tool `standoff` in front of
// (or above) its surface.
Approach Target(Scene* scene, std::mt19937_64* rng, double x, double y, double z, bool from_above,
                double standoff, Footprint* footprint) {
  const bool can = Uniform(rng, 0, 1) < 0.5;
  const double r = Uniform(rng, 0.025, 0.035), h = Uniform(rng, 0.07, 0.14);
  if (can) {
    scene->Cylinder("target", r, h, x, y, z + 0.5 * h);
  } else {
    scene->Box("target", 2 * r, 2 * r, h, x, y, z + 0.5 * h);
  }
  *footprint = {x, y, r * (can ? 1.0 : std::sqrt(2.0))};
  Approach a;
  a.from_above = from_above;
  a.position = from_above ? Eigen::Vector3d(x, y, z + h + standoff)
                          : Eigen::Vector3d(x - r - standoff, y, z + 0.5 * h);
  return a;
}

Approach Shelf(Scene* scene, std::mt19937_64* rng, double s, double standoff) {
  const double width = 0.7 * s, depth = 0.32 * s, t = 0.02;
  const double boards[3] = {0.12 * s, 0.42 * s, 0.72 * s};
  for (int k = 0; k < 3; ++k) {
    scene->Box("board_" + std::to_string(k), depth, width, t, 0.5 * depth, 0, boards[k]);
  }
  const double height = boards[2] - boards[0] + t;
  const double middle = 0.5 * (boards[0] + boards[2]);
  scene->Box("side_left", depth, t, height, 0.5 * depth, 0.5 * width + 0.5 * t, middle);
  scene->Box("side_right", depth, t, height, 0.5 * depth, -0.5 * width - 0.5 * t, middle);
  scene->Box("back", t, width, height, depth + 0.5 * t, 0, middle);
  const double surface = boards[1] + 0.5 * t;
  const double half = 0.5 * width - 0.13;
  Footprint target;
  const Approach a = Target(scene, rng, Uniform(rng, 0.07, 0.14 * s), Uniform(rng, -half, half),
                            surface, false, standoff, &target);
  Clutter(scene, rng, target, surface, 0.02, depth - 0.02, 0.5 * width - 0.01, false,
          2 + static_cast<int>(Uniform(rng, 0, 3)));
  return a;
}

Approach Cubby(Scene* scene, std::mt19937_64* rng, double s, double standoff) {
  const double size = 0.56 * s, depth = 0.3 * s, t = 0.02, bottom = 0.12 * s;
  const double centre = bottom + 0.5 * size;
  for (int k = 0; k < 3; ++k) {
    scene->Box("shelf_" + std::to_string(k), depth, size, t, 0.5 * depth, 0,
               bottom + 0.5 * k * (size - t) + 0.5 * t);
    scene->Box("wall_" + std::to_string(k), depth, t, size, 0.5 * depth,
               (0.5 * k - 0.5) * (size - t), centre);
  }
  scene->Box("back", t, size, size, depth + 0.5 * t, 0, centre);
  const int column = Uniform(rng, 0, 1) < 0.5 ? 0 : 1, row = Uniform(rng, 0, 1) < 0.5 ? 0 : 1;
  const double cell = 0.5 * (size - t);
  const double y = (column - 0.5) * cell, floor = bottom + row * cell + t;
  Footprint target;
  return Target(scene, rng, Uniform(rng, 0.07, 0.14 * s), y + Uniform(rng, -0.02, 0.02), floor,
                false, standoff, &target);
}

void TableTop(Scene* scene, double s) {
  scene->Box("table", 0.7 * s, 1.0 * s, 0.04, 0.35 * s - 0.05, 0, -0.03);
}

Approach Bin(Scene* scene, std::mt19937_64* rng, double s, double standoff) {
  TableTop(scene, s);
  const double length = 0.32 * s, width = 0.4 * s, height = 0.16 * s, t = 0.015;
  const double x = 0.05 * s + 0.5 * length;
  scene->Box("bin_front", t, width, height, x - 0.5 * length, 0, 0.5 * height - 0.01);
  scene->Box("bin_back", t, width, height, x + 0.5 * length, 0, 0.5 * height - 0.01);
  scene->Box("bin_left", length, t, height, x, 0.5 * width, 0.5 * height - 0.01);
  scene->Box("bin_right", length, t, height, x, -0.5 * width, 0.5 * height - 0.01);
  Footprint target;
  const Approach a =
      Target(scene, rng, x + Uniform(rng, -0.4, 0.4) * (0.5 * length - 0.07),
             Uniform(rng, -0.4, 0.4) * (0.5 * width - 0.07), -0.01, true, standoff, &target);
  Clutter(scene, rng, target, -0.01, x - 0.5 * length + 0.02, x + 0.5 * length - 0.02,
          0.5 * width - 0.02, true, 1 + static_cast<int>(Uniform(rng, 0, 2)));
  return a;
}

Approach Cage(Scene* scene, std::mt19937_64* rng, double s, double standoff) {
  const double depth = 0.34 * s, width = 0.36 * s, t = 0.02, floor = 0.22 * s, top = 0.6 * s;
  scene->Box("cage_base", depth, width, t, 0.5 * depth, 0, floor);
  scene->Box("cage_top", depth, width, t, 0.5 * depth, 0, top);
  scene->Box("cage_back", t, width, top - floor, depth + 0.5 * t, 0, 0.5 * (floor + top));
  scene->Box("cage_left", depth, t, top - floor, 0.5 * depth, 0.5 * width + 0.5 * t,
             0.5 * (floor + top));
  scene->Box("cage_right", depth, t, top - floor, 0.5 * depth, -0.5 * width - 0.5 * t,
             0.5 * (floor + top));
  // A bare flange's wrist is wider than the object: the object stands on a plinth, so that
  // the wrist clears the cage's floor.
  const double plinth = standoff > 0.04 ? 0.1 : 0.0;
  const double surface = floor + 0.5 * t + plinth;
  const double x = Uniform(rng, 0.1, 0.18 * s), y = Uniform(rng, -0.3, 0.3) * (0.5 * width - 0.08);
  if (plinth > 0.0) scene->Box("plinth", 0.06, 0.06, plinth, x, y, surface - 0.5 * plinth);
  Footprint target;
  const Approach a = Target(scene, rng, x, y, surface, false, standoff, &target);
  // Two bars across the open front, one below and one above the way in: 19 cm apart for the
  // Panda's hand, wider for a bare flange whose wrist sits off the tool axis.
  const double above = standoff > 0.04 ? 0.2 * s : 0.11;
  scene->Cylinder("bar_low", 0.01, width, 0.0, 0, a.position.z() - 0.08 * s, true);
  scene->Cylinder("bar_high", 0.01, width, 0.0, 0, a.position.z() + above, true);
  return a;
}

Approach Table(Scene* scene, std::mt19937_64* rng, double s, double standoff) {
  TableTop(scene, s);
  Footprint target;
  const Approach a = Target(scene, rng, Uniform(rng, 0.12, 0.38) * s, Uniform(rng, -0.3, 0.3) * s,
                            -0.01, true, standoff, &target);
  Clutter(scene, rng, target, -0.01, 0.05, 0.55 * s, 0.4 * s, true,
          3 + static_cast<int>(Uniform(rng, 0, 4)));
  // Half the tables stand under a shelf board that the arm must stay beneath.
  if (Uniform(rng, 0, 1) < 0.5)
    scene->Box("overhead", 0.4 * s, 0.9 * s, 0.02, 0.3 * s, 0, 0.62 * s);
  return a;
}

std::string Vector(const Eigen::VectorXd& q) {
  std::string text = "[";
  for (Eigen::Index j = 0; j < q.size(); ++j) text += (j ? ", " : "") + Num(q[j], 17);
  return text + "]";
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t k = static_cast<size_t>(std::ceil(fraction * values.size())) - 1;
  return values[std::min(k, values.size() - 1)];
}

}  // namespace

const std::vector<std::string>& ClutterFamilies() {
  static const std::vector<std::string> families = {"shelf", "cubby", "bin", "cage", "table"};
  return families;
}

const std::vector<ClutterMethod>& AllClutterMethods() {
  static const std::vector<ClutterMethod> methods = {
      ClutterMethod::kPosePlanner, ClutterMethod::kPoseStraightLine, ClutterMethod::kJointPlanner,
      ClutterMethod::kPathAlone, ClutterMethod::kZhangQp};
  return methods;
}

const char* ToString(ClutterMethod method) {
  switch (method) {
    case ClutterMethod::kPosePlanner:
      return "pose_planner";
    case ClutterMethod::kPoseStraightLine:
      return "pose_straight_line";
    case ClutterMethod::kJointPlanner:
      return "joint_planner";
    case ClutterMethod::kPathAlone:
      return "path_alone";
    case ClutterMethod::kZhangQp:
      break;
  }
  return "zhang_qp";
}

bool ParseClutterMethod(const std::string& name, ClutterMethod* method) {
  for (ClutterMethod m : AllClutterMethods()) {
    if (name == ToString(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

std::vector<ClutterProblem> MakeClutterProblems(const ClutterOptions& options,
                                                std::vector<std::string>* skipped) {
  std::vector<ClutterProblem> problems;
  std::mt19937_64 rng(options.seed);
  for (const std::string& robot : options.robots) {
    const RobotSetup setup = Setup(robot);
    for (const std::string& family : ClutterFamilies()) {
      for (int index = 0; index < options.per_family; ++index) {
        bool kept = false;
        for (int draw = 0; draw < kMaxDraws && !kept; ++draw) {
          Scene scene;
          const double s = setup.scale;
          // The Panda's TCP sits between its fingertips; the bare flanges keep 5 cm off.
          const double standoff = robot == "panda" ? 0.03 : 0.05;
          const Approach a = family == "shelf"   ? Shelf(&scene, &rng, s, standoff)
                             : family == "cubby" ? Cubby(&scene, &rng, s, standoff)
                             : family == "bin"   ? Bin(&scene, &rng, s, standoff)
                             : family == "cage"  ? Cage(&scene, &rng, s, standoff)
                                                 : Table(&scene, &rng, s, standoff);
          const double front = Uniform(&rng, 0.36, 0.46) * s;
          const double yaw = Uniform(&rng, -0.6, 0.6);
          const Eigen::Vector3d goal = Scene::Place(a.position, front, yaw);
          ClutterProblem p;
          p.family = family;
          p.robot = robot;
          p.name = family + "_" + robot + "_" + std::to_string(index);
          std::ostringstream head;
          head << "description: clutter benchmark, " << p.name << " (seed " << options.seed
               << ")\nrobot: {urdf: '" << setup.urdf << "', tip: " << setup.tip
               << "}\ntrajectory: {duration: auto}\nstart: {position: " << setup.ready << "}\n"
               << scene.Yaml(front, yaw);
          std::ostringstream pose;
          pose << "goal:\n  end_effector:\n    position: [" << Num(goal.x()) << ", "
               << Num(goal.y()) << ", " << Num(goal.z()) << "]\n    rpy: "
               << (a.from_above ? "[" + Num(kPi) + ", 0, " + Num(yaw) + "]"
                                : "[0, " + Num(kPi / 2) + ", " + Num(yaw) + "]")
               << "\n";
          p.pose_yaml = head.str() + pose.str();
          // The QP is a velocity controller: it leaves at its first command, not from rest.
          std::string controller = head.str();
          const std::string at_rest = "start: {position: " + setup.ready + "}";
          controller.replace(controller.find(at_rest), at_rest.size(),
                             "start: {position: " + setup.ready + ", velocity: free}");
          p.controller_yaml = controller + pose.str();
          try {
            const LoadedProblem loaded = LoadProblemFromString(p.pose_yaml, p.name + ".yaml", ".");
            const CollisionScene collision =
                MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry);
            TipTarget target;
            target.position = goal;
            target.orientation = loaded.spec.goal.end_effector_orientation;
            PositionIkOptions ik;
            ik.solutions = 20;
            ik.attempts = 400;
            ik.seed = static_cast<unsigned>(options.seed + draw);
            double best = kGoalClearance;
            Eigen::VectorXd chosen;
            // The joint goal: clear of the arm itself, the clearest of the obstacles, each
            // joint wound nearest the start, and not one only a fold of the arm reaches.
            for (const Eigen::VectorXd& found : SolveTipIk(*loaded.robot, target, ik).solutions) {
              const Eigen::VectorXd q =
                  UnfoldedNearest(*loaded.robot, collision, found, loaded.spec.start.position);
              const ConfigurationClearance measured =
                  MeasureConfiguration(*loaded.robot, collision, q);
              if (measured.clearance > 0.0 && measured.obstacle_clearance > best &&
                  !LineTouchesItself(*loaded.robot, collision, loaded.spec.start.position, q)) {
                best = measured.obstacle_clearance;
                chosen = q;
              }
            }
            if (chosen.size() == 0) continue;
            p.joint_yaml = head.str() + "goal: {position: " + Vector(chosen) + "}\n";
            kept = true;
            problems.push_back(p);
          } catch (const Error&) {
            continue;  // the start collides with this draw's scene
          }
        }
        if (!kept) {
          if (skipped) {
            skipped->push_back("no " + family + " problem for the " + robot + " in " +
                               std::to_string(kMaxDraws) +
                               " draws (no IK solution 1 cm clear, or the start collides)");
          }
          break;
        }
      }
    }
  }
  return problems;
}

std::string ClutterYaml(const ClutterProblem& problem, ClutterMethod method) {
  switch (method) {
    case ClutterMethod::kPosePlanner:  // the defaults: `auto` plans around the obstacles
      return problem.pose_yaml;
    case ClutterMethod::kPoseStraightLine:
      return problem.pose_yaml + "initialization: straight_line\n";
    case ClutterMethod::kJointPlanner:
      return problem.joint_yaml;
    case ClutterMethod::kPathAlone:
      return problem.joint_yaml +
             "initialization: {method: planner, candidates: 1}\nsolver: {max_iterations: 0}\n";
    case ClutterMethod::kZhangQp:
      return problem.controller_yaml + "planner: zhang_qp\n";
  }
  return problem.pose_yaml;
}

std::vector<ClutterOutcome> RunClutter(const std::vector<ClutterProblem>& problems,
                                       const std::vector<ClutterMethod>& methods,
                                       const ClutterOptions& options, const Progress& progress) {
  const int runs = static_cast<int>(problems.size() * methods.size());
  std::vector<ClutterOutcome> outcomes(runs);
  std::mutex mutex;
  int next = 0, done = 0;
  auto work = [&] {
    for (;;) {
      int r;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (next == runs) return;
        r = next++;
      }
      const ClutterProblem& problem = problems[r / methods.size()];
      ClutterOutcome& o = outcomes[r];
      o.problem = r / static_cast<int>(methods.size());
      o.method = methods[r % methods.size()];
      try {
        const LoadedProblem loaded = LoadProblemFromString(
            ClutterYaml(problem, o.method), problem.name + ".yaml", ".", options.overrides);
        const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
        const Report& report = result.report;
        o.time_s = report.timing_ms.total / 1e3;
        o.m_avg = report.manipulability_optimized.avg;
        o.m_min = report.manipulability_optimized.min;
        for (const Requirement& q : report.requirements) {
          // The path alone is not optimised: that it did not converge says nothing.
          if (o.method == ClutterMethod::kPathAlone && q.name == "converged") continue;
          if (!q.met) o.failure += (o.failure.empty() ? "" : "; ") + q.name + ": " + q.detail;
        }
        o.solved = o.failure.empty() && std::isfinite(o.m_avg);
        o.initial_feasible = report.collision_checked && report.min_clearance_initial >= 0.0;
      } catch (const Error& e) {
        o.failure = e.what();
      }
      if (progress) {
        const std::lock_guard<std::mutex> lock(mutex);
        progress(++done, runs, problem.name + " " + ToString(o.method));
      }
    }
  };
  std::vector<std::thread> workers;
  for (int j = 1; j < std::clamp(options.jobs, 1, std::max(runs, 1)); ++j)
    workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  return outcomes;
}

void WriteClutterTable(const std::vector<ClutterProblem>& problems,
                       const std::vector<ClutterMethod>& methods,
                       const std::vector<ClutterOutcome>& outcomes, std::ostream& out) {
  out << "| family | method | solved | median time [ms] | p90 time [ms] | m avg | min m |\n"
      << "|---|---|---|---|---|---|---|\n";
  std::vector<std::string> rows = ClutterFamilies();
  rows.push_back("all");
  auto figure = [](double v, const char* format) {
    if (!std::isfinite(v)) return std::string("–");
    char text[32];
    std::snprintf(text, sizeof(text), format, v);
    return std::string(text);
  };
  for (const std::string& family : rows) {
    for (ClutterMethod method : methods) {
      std::vector<double> times;
      double m_avg = 0, m_min = 0;
      int solved = 0, count = 0;
      for (const ClutterOutcome& o : outcomes) {
        if (o.method != method) continue;
        if (family != "all" && problems[o.problem].family != family) continue;
        ++count;
        times.push_back(1e3 * o.time_s);
        if (!o.solved) continue;
        ++solved;
        m_avg += o.m_avg;
        m_min += o.m_min;
      }
      if (count == 0) continue;
      out << "| " << family << " | " << ToString(method) << " | " << solved << "/" << count << " ("
          << figure(100.0 * solved / count, "%.0f") << " %) | "
          << figure(Percentile(times, 0.5), "%.0f") << " | "
          << figure(Percentile(times, 0.9), "%.0f") << " | "
          << figure(solved ? m_avg / solved : NAN, "%.3f") << " | "
          << figure(solved ? m_min / solved : NAN, "%.3f") << " |\n";
    }
  }
}

void WriteClutterCsv(const std::vector<ClutterProblem>& problems,
                     const std::vector<ClutterOutcome>& outcomes, std::ostream& out) {
  out << "problem,family,robot,method,solved,time_s,m_avg,m_min,initial_collision_free,failure\n";
  for (const ClutterOutcome& o : outcomes) {
    std::string failure = o.failure;
    std::replace(failure.begin(), failure.end(), '"', '\'');
    const ClutterProblem& p = problems[o.problem];
    out << p.name << "," << p.family << "," << p.robot << "," << ToString(o.method) << ","
        << (o.solved ? 1 : 0) << "," << CsvNumber(o.time_s) << "," << CsvNumber(o.m_avg) << ","
        << CsvNumber(o.m_min) << "," << (o.initial_feasible ? 1 : 0) << ",\"" << failure << "\"\n";
  }
}

}  // namespace manipopt::bench
