// The files `manipopt solve` writes: trajectory.csv, trajectory.json (ROS JointTrajectory
// layout), report.json and manipulability.svg. No writer ever prints NaN or infinity.
#pragma once

#include <ostream>
#include <string>

#include <manipopt/solver/planner.h>

namespace manipopt {

void WriteTrajectoryCsv(const DenseSamples& samples, const RobotModel& robot, std::ostream& out);
void WriteTrajectoryJson(const DenseSamples& samples, const RobotModel& robot, std::ostream& out);
void WriteReportJson(const Report& report, std::ostream& out);
/// m(t) and σ_min(t) of the initial and optimised trajectories, two stacked panels.
void WriteManipulabilitySvg(const PlanResult& result, const std::string& title, std::ostream& out);

/// Writes all four into `directory` (created if missing). Throws manipopt::Error if a file
/// cannot be written.
void WriteOutputs(const PlanResult& result, const RobotModel& robot, const std::string& title,
                  const std::string& directory);

/// Text safe inside SVG/XML elements and single-quoted attributes.
std::string XmlEscape(const std::string& text);

}  // namespace manipopt
