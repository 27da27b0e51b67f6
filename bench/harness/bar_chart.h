// A grouped bar chart as a standalone SVG (Fig. 5: one group per number of initialisations,
// one bar per method), two panels sharing the groups.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace manipopt::bench {

struct BarPanel {
  std::string y_label;
  /// values[series][group]; non-finite values draw no bar.
  std::vector<std::vector<double>> values;
};

struct BarChart {
  std::string title;
  std::string subtitle;  ///< under the title (what was run: robot, seed, problems); may be empty
  std::string x_label;
  std::vector<std::string> groups;  ///< labels under each group
  std::vector<std::string> series;  ///< legend entries
  std::vector<BarPanel> panels;     ///< drawn top to bottom
};

void WriteBarChartSvg(const BarChart& chart, std::ostream& out);

}  // namespace manipopt::bench
