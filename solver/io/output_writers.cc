// Output writers.
#include <manipopt/solver/io/output_writers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/solver/io/file_output.h>
#include <manipopt/solver/io/json_writer.h>
#include <manipopt/solver/io/viewer_writer.h>

namespace manipopt {
namespace {

// CSV cells: shortest round-trip text, and 0 in place of a non-finite value (never printed).
std::string Cell(double value) {
  return JsonWriter::FormatNumber(std::isfinite(value) ? value : 0.0);
}

void WriteStatistic(JsonWriter& json, const char* key, const Statistic& s) {
  json.Key(key).BeginObject();
  json.Key("avg").Value(s.avg).Key("min").Value(s.min).Key("max").Value(s.max);
  json.EndObject();
}

std::string Number(double value, const char* format = "%.3g") {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// Rounds a positive axis bound up to 1, 2, 4 or 5 × 10^k, so that grid steps are round.
double RoundUp(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v * 1.05)));
  for (double step : {1.0, 2.0, 4.0, 5.0}) {
    if (step * decade >= v * 1.05) return step * decade;
  }
  return 10.0 * decade;
}

// A dashed horizontal line across a panel at a value, labelled (m_max on the m(t) panel).
struct Reference {
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN: none
  std::string label;
};

// One panel of the SVG: two series against time, from 0 (or below, for negative values): the
// initial series against its own times, the optimised one against its own (a retimed optimum
// is longer than the initial trajectory); the time axis spans both.
void Panel(std::ostream& out, double top, const std::string& label,
           const std::vector<double>& initial_times, const std::vector<double>& initial,
           const std::vector<double>& optimized_times, const std::vector<double>& optimized,
           const Reference& reference = {}) {
  constexpr double kLeft = 80, kWidth = 620, kHeight = 200;
  const bool has_reference = std::isfinite(reference.value);
  double y_max = has_reference ? std::max(0.0, reference.value) : 0.0;
  double y_min = has_reference ? std::min(0.0, reference.value) : 0.0;
  for (const auto* series : {&initial, &optimized}) {
    for (double v : *series) {
      if (!std::isfinite(v)) continue;
      y_max = std::max(y_max, v);
      y_min = std::min(y_min, v);
    }
  }
  y_max = y_max > 0.0 ? RoundUp(y_max) : (y_min < 0.0 ? 0.0 : 1.0);
  if (y_min < 0.0) y_min = -RoundUp(-y_min);
  double t0 = 0.0, t1 = 0.0;
  bool any = false;
  for (const auto* times : {&initial_times, &optimized_times}) {
    if (times->empty()) continue;
    t0 = any ? std::min(t0, times->front()) : times->front();
    t1 = any ? std::max(t1, times->back()) : times->back();
    any = true;
  }
  t1 = std::max(t1, t0 + 1e-9);
  auto x = [&](double time) { return kLeft + kWidth * (time - t0) / (t1 - t0); };
  auto y = [&](double v) {
    const double clamped = std::isfinite(v) ? std::clamp(v, y_min, y_max) : 0.0;
    return top + kHeight * (y_max - clamped) / (y_max - y_min);
  };

  out << "<rect x='" << kLeft << "' y='" << top << "' width='" << kWidth << "' height='" << kHeight
      << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {  // y grid and ticks
    const double v = y_min + (y_max - y_min) * i / 4;
    out << "<line x1='" << kLeft << "' x2='" << kLeft + kWidth << "' y1='" << y(v) << "' y2='"
        << y(v) << "' stroke='#ddd'/>\n<text x='" << kLeft - 6 << "' y='" << y(v) + 4
        << "' text-anchor='end' font-size='11'>" << Number(v) << "</text>\n";
  }
  for (int i = 0; i <= 5; ++i) {  // x ticks
    const double time = t0 + (t1 - t0) * i / 5;
    out << "<text x='" << x(time) << "' y='" << top + kHeight + 15
        << "' text-anchor='middle' font-size='11'>" << Number(time, "%.3g") << "</text>\n";
  }
  out << "<text x='" << kLeft - 55 << "' y='" << top + kHeight / 2
      << "' font-size='13' text-anchor='middle' transform='rotate(-90 " << kLeft - 55 << " "
      << top + kHeight / 2 << ")'>" << label << "</text>\n";
  out << "<text x='" << kLeft + kWidth / 2 << "' y='" << top + kHeight + 32
      << "' font-size='12' text-anchor='middle'>time [s]</text>\n";
  auto polyline = [&](const std::vector<double>& times, const std::vector<double>& values,
                      const char* style) {
    out << "<polyline fill='none' " << style << " points='";
    const size_t count = std::min(times.size(), values.size());
    for (size_t k = 0; k < count; ++k) out << x(times[k]) << "," << y(values[k]) << " ";
    out << "'/>\n";
  };
  if (has_reference) {
    out << "<line x1='" << kLeft << "' x2='" << kLeft + kWidth << "' y1='" << y(reference.value)
        << "' y2='" << y(reference.value)
        << "' stroke='#2ca02c' stroke-width='1.2' stroke-dasharray='3 3'/>\n<text x='"
        << kLeft + kWidth - 4 << "' y='" << y(reference.value) - 4
        << "' text-anchor='end' font-size='11' fill='#2ca02c'>" << XmlEscape(reference.label)
        << "</text>\n";
  }
  polyline(initial_times, initial, "stroke='#d62728' stroke-width='1.5' stroke-dasharray='6 4'");
  polyline(optimized_times, optimized, "stroke='#1f77b4' stroke-width='2'");
}

// How long each phase took and where LM's time went.
void WriteTimings(JsonWriter& json, const Report& r) {
  json.Key("timing_ms").BeginObject();
  json.Key("init").Value(r.timing_ms.init).Key("build").Value(r.timing_ms.build);
  json.Key("solve").Value(r.timing_ms.solve).Key("check").Value(r.timing_ms.check);
  json.Key("report").Value(r.timing_ms.report).Key("total").Value(r.timing_ms.total);
  json.EndObject();
  const SolveBreakdown& b = r.solve_breakdown;
  json.Key("solve_breakdown").BeginObject();
  json.Key("residual_evaluations").Value(b.residual_evaluations);
  json.Key("jacobian_evaluations").Value(b.jacobian_evaluations);
  json.Key("rejected_steps").Value(b.rejected_steps);
  json.Key("preprocess_ms").Value(b.preprocess).Key("residuals_ms").Value(b.residuals);
  json.Key("jacobians_ms").Value(b.jacobians).Key("linear_solver_ms").Value(b.linear_solver);
  json.EndObject();
}

// With a tip path: how closely each trajectory follows it.
void WritePathTracking(JsonWriter& json, const Report& r) {
  if (!r.path_tracking_optimized.checked) return;
  json.Key("path_tracking").BeginObject();
  for (const auto& [name, t] :
       {std::pair<const char*, const PathTracking*>{"initial", &r.path_tracking_initial},
        {"optimized", &r.path_tracking_optimized}}) {
    json.Key(name).BeginObject();
    json.Key("max_error").Value(t->max_distance).Key("rms_error").Value(t->rms_distance);
    json.Key("max_orientation_error").Value(t->max_angle);
    json.Key("rms_orientation_error").Value(t->rms_angle);
    json.Key("worst_time").Value(t->worst_time).Key("samples").Value(t->samples);
    json.EndObject();
  }
  json.EndObject();
}

// The sections only some plans have: IK goals, the collision check, held joints.
void WriteWhereApplicable(JsonWriter& json, const Report& r) {
  if (r.ik_solutions > 0) {
    json.Key("ik").BeginObject();
    json.Key("solutions").Value(r.ik_solutions);
    json.Key("collision_free").Value(r.ik_collision_free);
    json.Key("best_line_min_manipulability").Value(r.ik_best_min_manipulability);
    json.EndObject();
  }
  if (r.collision_checked) {
    json.Key("min_clearance").BeginObject();
    json.Key("initial").Value(r.min_clearance_initial);
    json.Key("optimized").Value(r.min_clearance_optimized);
    json.Key("where").Value(r.min_clearance_where);
    json.Key("geometry").Value(r.checked_geometry);
    json.Key("samples").Value(static_cast<double>(r.collision_samples));
    json.EndObject();
  }
  if (!r.held_joints.empty()) {
    json.Key("held_joints").BeginArray();
    for (const HeldJoint& held : r.held_joints) {
      json.BeginObject().Key("name").Value(held.name).Key("position").Value(held.position);
      json.Key("from").Value(held.given ? "robot.fixed_joints" : "zero").EndObject();
    }
    json.EndArray();
  }
}

// A many-start plan's candidates in order (empty for a single start).
void WriteCandidates(JsonWriter& json, const Report& r) {
  json.Key("candidates").BeginArray();
  for (const CandidateOutcome& c : r.candidates) {
    json.BeginObject();
    json.Key("start").Value(c.start);
    json.Key("status").Value(ToString(c.status));
    json.Key("manipulability_avg").Value(c.manipulability.avg);
    json.Key("manipulability_min").Value(c.manipulability.min);
    json.Key("min_clearance").Value(c.min_clearance);
    json.Key("unmet").BeginArray();
    for (const std::string& name : c.unmet) json.Value(name);
    json.EndArray();
    json.Key("chosen").Value(c.chosen);
    json.EndObject();
  }
  json.EndArray();
}

}  // namespace

void WriteTrajectoryCsv(const DenseSamples& s, const RobotModel& robot, std::ostream& out) {
  out << "t";
  for (const std::string& name : robot.joint_names()) out << "," << name << "_pos";
  for (const std::string& name : robot.joint_names()) out << "," << name << "_vel";
  for (const std::string& name : robot.joint_names()) out << "," << name << "_acc";
  out << ",manipulability,sigma_min" << (s.clearance.empty() ? "" : ",clearance") << "\n";
  for (size_t k = 0; k < s.times.size(); ++k) {
    out << Cell(s.times[k]);
    for (const auto* series : {&s.positions, &s.velocities, &s.accelerations}) {
      for (int j = 0; j < (*series)[k].size(); ++j) out << "," << Cell((*series)[k][j]);
    }
    out << "," << Cell(s.manipulability[k]) << "," << Cell(s.sigma_min[k]);
    if (!s.clearance.empty()) out << "," << Cell(s.clearance[k]);
    out << "\n";
  }
}

void WriteTrajectoryJson(const DenseSamples& s, const RobotModel& robot, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject();
  json.Key("joint_names").BeginArray();
  for (const std::string& name : robot.joint_names()) json.Value(name);
  json.EndArray();
  json.Key("points").BeginArray();
  for (size_t k = 0; k < s.times.size(); ++k) {
    json.BeginObject();
    json.Key("positions").Array(s.positions[k]);
    json.Key("velocities").Array(s.velocities[k]);
    json.Key("accelerations").Array(s.accelerations[k]);
    json.Key("time_from_start").Value(s.times[k]);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  out << "\n";
}

void WriteReportJson(const Report& r, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject();
  json.Key("status").Value(ToString(r.status));
  json.Key("method").Value(r.method);
  json.Key("initialization").Value(r.initialization);
  json.Key("iterations").Value(r.iterations);
  json.Key("termination").Value(r.termination);
  json.Key("linear_solver").Value(r.linear_solver);
  json.Key("m_max").Value(r.m_max);
  json.Key("duration").Value(r.duration);
  json.Key("retime_factor").Value(r.retime_factor);
  WriteTimings(json, r);
  json.Key("manipulability").BeginObject();
  WriteStatistic(json, "initial", r.manipulability_initial);
  WriteStatistic(json, "optimized", r.manipulability_optimized);
  json.EndObject();
  json.Key("sigma_min").BeginObject();
  WriteStatistic(json, "initial", r.sigma_min_initial);
  WriteStatistic(json, "optimized", r.sigma_min_optimized);
  json.EndObject();
  json.Key("smoothness_cost").BeginObject();
  json.Key("initial").Value(r.smoothness_initial).Key("optimized").Value(r.smoothness_optimized);
  json.EndObject();
  json.Key("max_joint_speed").Value(r.max_joint_speed);
  json.Key("max_joint_acceleration").Value(r.max_joint_acceleration);
  json.Key("start_error").Value(r.start_error);
  json.Key("goal_error").Value(r.goal_error);
  json.Key("start_velocity_error").Value(r.start_velocity_error);
  json.Key("goal_velocity_error").Value(r.goal_velocity_error);
  json.Key("tip_error").Value(r.tip_error);
  json.Key("tip_orientation_error").Value(r.tip_orientation_error);
  json.Key("waypoint_errors").BeginArray();
  for (const Report::WaypointError& w : r.waypoint_errors) {
    json.BeginObject().Key("time").Value(w.time).Key("error").Value(w.distance);
    json.Key("orientation_error").Value(w.angle).EndObject();
  }
  json.EndArray();
  WritePathTracking(json, r);
  // null where a 1 cm/s tip motion along x is impossible (J has lost that direction).
  json.Key("max_joint_speed_for_tip_cm_per_s").BeginObject();
  json.Key("initial").Value(r.tip_speed_joint_initial);
  json.Key("optimized").Value(r.tip_speed_joint_optimized);
  json.EndObject();
  WriteWhereApplicable(json, r);
  json.Key("factor_costs").BeginObject();
  for (const auto& [name, cost] : r.factor_costs) json.Key(name).Value(cost);
  json.EndObject();
  json.Key("requirements").BeginArray();
  for (const Requirement& q : r.requirements) {
    json.BeginObject().Key("name").Value(q.name).Key("met").Value(q.met);
    json.Key("detail").Value(q.detail).EndObject();
  }
  json.EndArray();
  // null, or why the optimum was set aside for an earlier iterate (Report::fallback).
  json.Key("fallback");
  if (r.fallback.empty()) {
    json.Null();
  } else {
    json.Value(r.fallback);
  }
  WriteCandidates(json, r);
  json.Key("warnings").BeginArray();
  for (const std::string& w : r.warnings) json.Value(w);
  json.EndArray();
  json.EndObject();
  out << "\n";
}

void WriteManipulabilitySvg(const PlanResult& result, const std::string& title,
                            const std::string& unit, std::ostream& out) {
  const DenseSamples& a = result.initial_samples;
  const DenseSamples& b = result.optimized_samples;
  const bool clearance = !a.clearance.empty() && !b.clearance.empty();
  const int height = clearance ? 870 : 600;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='760' height='" << height
      << "' font-family='sans-serif'>\n<rect width='760' height='" << height
      << "' fill='white'/>\n";
  out << "<text x='390' y='24' font-size='15' text-anchor='middle'>" << XmlEscape(title)
      << "</text>\n";
  Panel(out, 50, "manipulability m [" + XmlEscape(unit) + "]", a.times, a.manipulability, b.times,
        b.manipulability, {result.report.m_max, "m_max " + Number(result.report.m_max, "%.4g")});
  Panel(out, 320, "smallest singular value", a.times, a.sigma_min, b.times, b.sigma_min);
  if (clearance) {
    Panel(out, 590, "least clearance [m]", a.times, a.clearance, b.times, b.clearance);
  }
  // Legend.
  const int legend = height - 34;
  out << "<line x1='480' x2='510' y1='" << legend << "' y2='" << legend
      << "' stroke='#d62728' stroke-width='1.5' stroke-dasharray='6 4'/><text x='515' y='"
      << legend + 4 << "' font-size='12'>initial</text>\n<line x1='580' x2='610' y1='" << legend
      << "' y2='" << legend << "' stroke='#1f77b4' stroke-width='2'/><text x='615' y='"
      << legend + 4 << "' font-size='12'>optimised</text>\n</svg>\n";
}

std::string ChartTitle(const std::string& config_path, const Report& report) {
  return std::filesystem::path(config_path).filename().string() + ": m(t), " +
         (report.collision_checked ? "σ_min(t) and clearance" : "σ_min(t)") +
         ", initial and optimised";
}

void WriteOutputs(const PlanResult& result, const ProblemSpec& spec, const RobotModel& robot,
                  const RobotGeometry& geometry, const std::string& title,
                  const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw Error("cannot create output folder: " + error.message(), directory);
  // Each file is written whole or not at all (WriteFileAtomically). The viewer inlines the
  // texts of the others, so those are made once, in memory.
  auto text = [](auto writer) {
    std::ostringstream out;
    writer(out);
    return out.str();
  };
  const std::string csv =
      text([&](std::ostream& o) { WriteTrajectoryCsv(result.optimized_samples, robot, o); });
  const std::string report = text([&](std::ostream& o) { WriteReportJson(result.report, o); });
  auto write = [&](const std::string& name, const std::string& contents) {
    WriteFileAtomically(directory + "/" + name, [&](std::ostream& o) { o << contents; });
  };
  write("trajectory.csv", csv);
  WriteFileAtomically(directory + "/trajectory.json", [&](std::ostream& o) {
    WriteTrajectoryJson(result.optimized_samples, robot, o);
  });
  write("report.json", report);
  WriteFileAtomically(directory + "/manipulability.svg", [&](std::ostream& o) {
    WriteManipulabilitySvg(result, title, ManipulabilityUnit(robot, spec.manipulability.rows), o);
  });
  if (spec.output.viewer) {
    const std::string scene =
        text([&](std::ostream& o) { WriteSceneJson(result, spec, robot, geometry, o); });
    write("scene.json", scene);
    WriteFileAtomically(directory + "/viewer.html",
                        [&](std::ostream& o) { WriteViewerHtml(scene, report, csv, o); });
  } else {
    // A viewer of an earlier plan must not stand beside this plan's files.
    for (const char* name : {"/scene.json", "/viewer.html"}) {
      std::filesystem::remove(directory + name, error);
      if (error)
        throw Error("cannot remove the earlier plan's file: " + error.message(), directory + name);
    }
  }
}

}  // namespace manipopt
