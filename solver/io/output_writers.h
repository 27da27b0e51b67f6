// The files `manipopt solve` writes: trajectory.csv, trajectory.json (ROS JointTrajectory
// layout), report.json, manipulability.svg, and the viewer's scene.json and viewer.html
// (solver/io/viewer_writer.h). No writer ever prints NaN or infinity.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <manipopt/solver/io/file_output.h>
#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

void WriteTrajectoryCsv(const DenseSamples& samples, const RobotModel& robot, std::ostream& out);
void WriteTrajectoryJson(const DenseSamples& samples, const RobotModel& robot, std::ostream& out);
void WriteReportJson(const Report& report, std::ostream& out);
/// \brief m(t) and σ_min(t) of the initial and optimised trajectories (and the clearance, with
/// obstacles), stacked panels; the m(t) panel's axis carries `unit` and a line at m_max.
void WriteManipulabilitySvg(const PlanResult& result, const std::string& title,
                            const std::string& unit, std::ostream& out);

/// \brief The chart's title for a plan of the config at `config_path`: what the panels show.
std::string ChartTitle(const std::string& config_path, const Report& report);

/// \brief Writes them all into `directory` (created if missing); scene.json and viewer.html only
/// with spec.output.viewer. `spec`, `robot` and `geometry` are those the plan was made from.
/// Throws manipopt::Error if a file cannot be written.
void WriteOutputs(const PlanResult& result, const ProblemSpec& spec, const RobotModel& robot,
                  const RobotGeometry& geometry, const std::string& title,
                  const std::string& directory);

}  // namespace manipopt
