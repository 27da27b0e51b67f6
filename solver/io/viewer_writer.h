// The 3-D viewer of a plan (docs/viewer.md): scene.json holds what the page draws besides the
// trajectory.csv columns and report.json (the robot's bodies and their poses at each frame, the
// obstacles, the tip paths, the manipulability ellipsoids, the nearest body); viewer.html is one
// self-contained page with those three files and three.js inlined, so that it opens offline.
#pragma once

#include <ostream>
#include <string>

#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// The most frames scene.json holds: a longer trajectory.csv is strided (every k-th row, and the
/// last), so that a long plan still gives a page a browser opens quickly.
constexpr int kMaxViewerFrames = 1000;

/// \brief scene.json of a plan made from `spec`, `robot` and `geometry` (the spec's obstacles and
/// robot bodies, as the planner's collision scene has them, and the visuals loaded).
void WriteSceneJson(const PlanResult& result, const ProblemSpec& spec, const RobotModel& robot,
                    const RobotGeometry& geometry, std::ostream& out);

/// \brief viewer.html from the texts of scene.json, report.json and trajectory.csv.
void WriteViewerHtml(const std::string& scene_json, const std::string& report_json,
                     const std::string& trajectory_csv, std::ostream& out);

/// \brief Rewrites directory/viewer.html from the scene.json, report.json and trajectory.csv
/// there (`manipopt view`). Throws manipopt::Error naming a file that is missing, unreadable or
/// not what `manipopt solve` writes.
void RewriteViewer(const std::string& directory);

}  // namespace manipopt
