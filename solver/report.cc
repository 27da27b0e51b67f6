// The report's small functions: statistics, the requirement rule, status names.
#include <manipopt/solver/report.h>

#include <algorithm>
#include <ostream>

namespace manipopt {

Statistic Summarise(const std::vector<double>& values) {
  Statistic s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.avg = sum / values.size();
  return s;
}

bool Report::all_requirements_met() const {
  return std::all_of(requirements.begin(), requirements.end(),
                     [](const Requirement& r) { return r.met; });
}

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kNotConverged:
      return "not_converged";
    case PlanStatus::kRequirementsNotMet:
      return "requirements_not_met";
    case PlanStatus::kFailed:
      break;
  }
  return "failed";
}

std::ostream& operator<<(std::ostream& out, PlanStatus status) { return out << ToString(status); }

}  // namespace manipopt
