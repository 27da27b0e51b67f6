// Grouped bar chart SVG: fixed layout, linear y from 0 to a rounded maximum.
#include "harness/bar_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <manipopt/solver/io/file_output.h>

namespace manipopt::bench {
namespace {

constexpr double kWidth = 720, kPanelHeight = 260, kLeft = 80, kRight = 150, kTop = 56;
constexpr double kPanelGap = 60, kBottom = 50;
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

std::string Fixed(double v, int digits = 1) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

// 1, 2 or 5 times a power of ten, at least `value`.
double NiceCeiling(double value) {
  if (!(value > 0)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= value * (1 - 1e-12)) return m * power;
  }
  return 10 * power;
}

}  // namespace

void WriteBarChartSvg(const BarChart& chart, std::ostream& out) {
  const double plot_width = kWidth - kLeft - kRight;
  const double height =
      kTop + chart.panels.size() * (kPanelHeight + kPanelGap) - kPanelGap + kBottom;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
      << Fixed(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
      << XmlEscape(chart.title) << "</text>\n";
  if (!chart.subtitle.empty()) {
    out << "<text x=\"" << kWidth / 2 << "\" y=\"40\" text-anchor=\"middle\" fill=\"#444\">"
        << XmlEscape(chart.subtitle) << "</text>\n";
  }
  const size_t groups = chart.groups.size(), series = chart.series.size();
  const double group_width = groups ? plot_width / groups : plot_width;
  const double bar_width = series ? 0.8 * group_width / series : 0;
  for (size_t p = 0; p < chart.panels.size(); ++p) {
    const BarPanel& panel = chart.panels[p];
    const double top = kTop + p * (kPanelHeight + kPanelGap), bottom = top + kPanelHeight;
    double highest = 0;
    for (const auto& s : panel.values) {
      for (double v : s) {
        if (std::isfinite(v)) highest = std::max(highest, v);
      }
    }
    const double y_max = NiceCeiling(highest);
    auto y = [&](double v) { return bottom - kPanelHeight * std::clamp(v / y_max, 0.0, 1.0); };
    // Axes, five ticks with grid lines, the y label.
    for (int t = 0; t <= 5; ++t) {
      const double v = y_max * t / 5;
      out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_width << "\" y1=\"" << Fixed(y(v))
          << "\" y2=\"" << Fixed(y(v)) << "\" stroke=\"#ddd\"/>\n"
          << "<text x=\"" << kLeft - 6 << "\" y=\"" << Fixed(y(v) + 4) << "\" text-anchor=\"end\">"
          << Fixed(v, y_max < 0.1  ? 3
                      : y_max < 10 ? 2
                                   : 0)
          << "</text>\n";
    }
    out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft << "\" y1=\"" << top << "\" y2=\""
        << bottom << "\" stroke=\"black\"/>\n<line x1=\"" << kLeft << "\" x2=\""
        << kLeft + plot_width << "\" y1=\"" << bottom << "\" y2=\"" << bottom
        << "\" stroke=\"black\"/>\n"
        << "<text transform=\"translate(20," << Fixed((top + bottom) / 2)
        << ") rotate(-90)\" text-anchor=\"middle\">" << XmlEscape(panel.y_label) << "</text>\n";
    for (size_t g = 0; g < groups; ++g) {
      const double x0 = kLeft + g * group_width + 0.1 * group_width;
      for (size_t s = 0; s < series && s < panel.values.size(); ++s) {
        if (g >= panel.values[s].size() || !std::isfinite(panel.values[s][g])) continue;
        const double v = panel.values[s][g];
        out << "<rect x=\"" << Fixed(x0 + s * bar_width) << "\" y=\"" << Fixed(y(v))
            << "\" width=\"" << Fixed(bar_width - 2) << "\" height=\"" << Fixed(bottom - y(v))
            << "\" fill=\"" << kColours[s % 5] << "\"><title>" << XmlEscape(chart.series[s]) << ", "
            << XmlEscape(chart.groups[g]) << ": " << v << "</title></rect>\n";
      }
      out << "<text x=\"" << Fixed(kLeft + (g + 0.5) * group_width) << "\" y=\"" << bottom + 16
          << "\" text-anchor=\"middle\">" << XmlEscape(chart.groups[g]) << "</text>\n";
    }
    out << "<text x=\"" << Fixed(kLeft + plot_width / 2) << "\" y=\"" << bottom + 34
        << "\" text-anchor=\"middle\">" << XmlEscape(chart.x_label) << "</text>\n";
  }
  for (size_t s = 0; s < series; ++s) {
    const double ly = kTop + 10 + 20 * s;
    out << "<rect x=\"" << kWidth - kRight + 15 << "\" y=\"" << ly - 10
        << "\" width=\"12\" height=\"12\" fill=\"" << kColours[s % 5] << "\"/>\n<text x=\""
        << kWidth - kRight + 32 << "\" y=\"" << ly << "\">" << XmlEscape(chart.series[s])
        << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace manipopt::bench
