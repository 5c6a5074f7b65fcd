#include "reports/figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace quadtune::reports {
namespace {

// Distinct on white and for the common colour-vision deficiencies as far as twelve colours allow.
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                    "#bcbd22", "#393b79", "#637939", "#ad494a"};

std::ostringstream numbers() {
  std::ostringstream s;
  s.precision(10);
  return s;
}

std::string axes(const Labels& labels) {
  return "set title " + gnuplot_quote(labels.title) + "\nset xlabel " + gnuplot_quote(labels.x) +
         "\nset ylabel " + gnuplot_quote(labels.y) + "\n";
}

std::string line_style(const std::string& colour, const std::string& extra = "lw 2") {
  return "lc rgb " + gnuplot_quote(colour) + " " + extra;
}

// "plot a, b, c", or an empty frame when there is nothing to draw.
std::string plot_command(const std::string& verb, const std::vector<std::string>& items) {
  if (items.empty())
    return "set label 1 'no data' at graph 0.5, graph 0.5 center\n" + verb + " NaN notitle\n";
  std::string out = verb + " ";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", \\\n  " : "") + items[i];
  return out + "\n";
}

std::string data_name(std::size_t i) {
  return "series-" + std::to_string(i) + ".dat";
}

constexpr const char* kTraceColumns =
    "# t u1 u2 u3 u4 phi theta psi phi_c theta_c psi_ref x y z x_ref y_ref z_ref\n";
enum TraceColumn {
  kT = 1,
  kU1,
  kU2,
  kU3,
  kU4,
  kPhi,
  kTheta,
  kPsi,
  kPhiC,
  kThetaC,
  kPsiRef,
  kX,
  kY,
  kZ,
  kXRef,
  kYRef,
  kZRef
};

std::string trace_table(const FlightTrace& f) {
  std::ostringstream s = numbers();
  s << kTraceColumns;
  for (std::size_t i = 0; i < f.t.size(); ++i)
    s << f.t[i] << ' ' << f.u1[i] << ' ' << f.u2[i] << ' ' << f.u3[i] << ' ' << f.u4[i] << ' '
      << f.phi[i] << ' ' << f.theta[i] << ' ' << f.psi[i] << ' ' << f.phi_c[i] << ' '
      << f.theta_c[i] << ' ' << f.psi_ref[i] << ' ' << f.x[i] << ' ' << f.y[i] << ' ' << f.z[i]
      << ' ' << f.x_ref[i] << ' ' << f.y_ref[i] << ' ' << f.z_ref[i] << '\n';
  return s.str();
}

GnuplotFigure flight_figure_base(const std::vector<FlightSeries>& series) {
  GnuplotFigure figure;
  for (std::size_t i = 0; i < series.size(); ++i)
    figure.data_files.emplace_back(data_name(i), trace_table(series[i].trace));
  return figure;
}

// The legend of a flight figure: in a strip of its own along the bottom of the canvas, which the
// panels leave free (kKeyStrip), so that it never covers or squeezes a plot.
constexpr double kKeyStrip = 0.1;
std::string bottom_key() {
  return "set key at screen 0.5, screen 0.01 center bottom horizontal samplen 3 width 1\n";
}

// One panel of a multiplot: each series' column, optionally with its command dashed (the
// panel's title says so; the legend names each series once).
std::string trace_panel(const std::vector<FlightSeries>& series, const std::string& ylabel,
                        int column, int command_column, bool key) {
  std::string out =
      "set ylabel " + gnuplot_quote(ylabel) + "\n" + (key ? bottom_key() : "unset key\n");
  std::vector<std::string> items;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string file = gnuplot_quote(data_name(i));
    items.push_back(file + " using 1:" + std::to_string(column) + " with lines " +
                    line_style(series[i].colour, "lw 1.5") + " title " +
                    gnuplot_quote(series[i].label));
    if (command_column > 0)
      items.push_back(file + " using 1:" + std::to_string(command_column) + " with lines " +
                      line_style(series[i].colour, "lw 1 dt 2") + " notitle");
  }
  return out + plot_command("plot", items);
}

// A multiplot grid that leaves the bottom strip to the legend; row_spacing (a share of the
// canvas) keeps a row's x label clear of the next row's title.
std::string panel_grid(int rows, int columns, const std::string& title, double row_spacing) {
  std::ostringstream s = numbers();
  s << "set multiplot layout " << rows << "," << columns << " title " << gnuplot_quote(title)
    << " margins 0.08, 0.98, " << kKeyStrip + 0.05 << ", 0.92 spacing 0.08, " << row_spacing
    << "\n";
  return s.str();
}

// Step curves from (x_min, 0) through every point to the end of the axis, one data file each.
std::vector<std::string> step_items(GnuplotFigure& figure, const std::vector<EcdfSeries>& series,
                                    double x_min, double x_max, const std::string& prefix,
                                    bool titled) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::ostringstream data = numbers();
    data << x_min << " 0\n";
    double last = 0.0;
    for (const EcdfPoint& p : series[i].points) {
      data << std::max(p.x, x_min) << ' ' << p.fraction << '\n';
      last = p.fraction;
    }
    data << x_max << ' ' << last << '\n';
    const std::string file = prefix + data_name(i);
    figure.data_files.emplace_back(file, data.str());
    items.push_back(gnuplot_quote(file) + " using 1:2 with steps " + line_style(series[i].colour) +
                    (titled ? " title " + gnuplot_quote(series[i].label) : " notitle"));
  }
  return items;
}

}  // namespace

std::string optimizer_colour(std::size_t index) {
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

GnuplotFigure ecdf_figure(const Labels& labels, const std::vector<EcdfSeries>& series, double x_min,
                          double x_max) {
  GnuplotFigure figure;
  std::ostringstream script = numbers();
  script << gnuplot_preamble(900, 480) << axes(labels) << "set logscale x\nset xrange [" << x_min
         << ":" << x_max << "]\nset yrange [0:1.02]\n";
  figure.script =
      script.str() + plot_command("plot", step_items(figure, series, x_min, x_max, "", true));
  return figure;
}

GnuplotFigure profile_figure(const std::string& title, const std::vector<ProfilePanel>& panels,
                             int log_base) {
  GnuplotFigure figure;
  std::ostringstream script = numbers();
  // The panels side by side above a strip of their own for the legend: a key inside a panel of a
  // multiplot is laid out in that panel's width, so with a dozen optimizers it grew up over the
  // middle plot. The legend is a key-only plot in the strip (NaN series in the same styles).
  constexpr double kStrip = 0.16;
  const double width = 1.0 / static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  script << gnuplot_preamble(1200, 560) << "set multiplot title " << gnuplot_quote(title)
         << "\nset logscale x " << log_base << "\nset yrange [0:1.02]\nunset key\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ProfilePanel& panel = panels[k];
    script << "set origin " << width * static_cast<double>(k) << ", " << kStrip << "\nset size "
           << width << ", " << 0.92 - kStrip << "\n"
           << axes(panel.labels) << "set xrange [" << panel.x_min << ":" << panel.x_max << "]\n";
    // Each panel's data files are named apart (GCC 12 warns falsely on "p" + to_string(k)).
    std::string prefix = std::to_string(k);
    prefix.insert(0, 1, 'p');
    prefix += '-';
    script << plot_command(
        "plot", step_items(figure, panel.series, panel.x_min, panel.x_max, prefix, false));
  }
  if (!panels.empty() && !panels[0].series.empty()) {
    script << "set origin 0, 0\nset size 1, " << kStrip
           << "\nunset title\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
           << "unset logscale x\nset xrange [0:1]\nset yrange [0:1]\n"
           << "set key center center horizontal samplen 3 width 1\n";
    std::vector<std::string> key;
    for (const EcdfSeries& s : panels[0].series)
      key.push_back("NaN with steps " + line_style(s.colour) + " title " + gnuplot_quote(s.label));
    script << plot_command("plot", key);
  }
  figure.script = script.str() + "unset multiplot\n";
  return figure;
}

GnuplotFigure convergence_figure(const Labels& labels, const std::vector<BandSeries>& series) {
  GnuplotFigure figure;
  std::string script = gnuplot_preamble(900, 520) + axes(labels) +
                       "set logscale x\nset logscale y\nset format y '%g'\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::ostringstream data = numbers();
    std::size_t rows = 0;
    for (const ConvergencePoint& p : series[i].points) {
      if (!(p.q1 > 0) || !std::isfinite(p.q3)) continue;  // a log axis shows positive J only
      data << p.evaluations << ' ' << p.q1 << ' ' << p.median << ' ' << p.q3 << '\n';
      ++rows;
    }
    if (rows == 0) continue;
    figure.data_files.emplace_back(data_name(i), data.str());
    const std::string file = gnuplot_quote(data_name(i));
    items.push_back(file + " using 1:2:4 with filledcurves fc rgb " +
                    gnuplot_quote(series[i].colour) +
                    " fs transparent solid 0.18 noborder notitle");
    items.push_back(file + " using 1:3 with lines " + line_style(series[i].colour) + " title " +
                    gnuplot_quote(series[i].label));
  }
  figure.script = script + plot_command("plot", items);
  return figure;
}

namespace {

// A staircase's value at x: the second objective of its last point at or before x, or `top` where
// it has none (not attained), never above `top`.
double staircase_at(const std::vector<std::array<double, 2>>& s, double x, double top) {
  double y = top;
  for (const auto& p : s) {
    if (p[0] > x) break;
    y = p[1];
  }
  return std::min(y, top);
}

}  // namespace

GnuplotFigure attainment_figure(const Labels& labels, const std::vector<AttainmentSeries>& series,
                                double x_min, double x_max, double y_min, double y_max,
                                bool log_x) {
  GnuplotFigure figure;
  std::ostringstream script = numbers();
  script << gnuplot_preamble(900, 600) << axes(labels) << (log_x ? "set logscale x\n" : "")
         << "set xrange [" << x_min << ":" << x_max << "]\nset yrange [" << y_min << ":" << y_max
         << "]\nset key top right\n";
  std::vector<std::string> bands, lines;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const AttainmentSeries& s = series[i];
    // The band as (x, 25% surface, 75% surface) with both steps at every breakpoint.
    std::vector<double> xs;
    for (const auto* surface : {&s.best, &s.worst})
      for (const auto& p : *surface)
        if (p[0] < x_max) xs.push_back(std::max(p[0], x_min));
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    xs.push_back(x_max);
    std::ostringstream band = numbers();
    double low = y_max, high = y_max;
    for (double x : xs) {
      band << x << ' ' << low << ' ' << high << '\n';
      low = staircase_at(s.best, x, y_max);
      high = staircase_at(s.worst, x, y_max);
      band << x << ' ' << low << ' ' << high << '\n';
    }
    const std::string band_file = "band-" + std::to_string(i) + ".dat";
    figure.data_files.emplace_back(band_file, band.str());
    bands.push_back(gnuplot_quote(band_file) + " using 1:2:3 with filledcurves fc rgb " +
                    gnuplot_quote(s.colour) + " fs transparent solid 0.15 noborder notitle");
    // The median as steps: down from the top at its first point, right after its last.
    std::ostringstream median = numbers();
    if (!s.median.empty()) {
      median << std::max(s.median.front()[0], x_min) << ' ' << y_max << '\n';
      for (const auto& p : s.median) median << std::max(p[0], x_min) << ' ' << p[1] << '\n';
      median << x_max << ' ' << s.median.back()[1] << '\n';
    }
    const std::string median_file = data_name(i);
    figure.data_files.emplace_back(median_file, median.str());
    if (!s.median.empty())
      lines.push_back(gnuplot_quote(median_file) + " using 1:2 with steps " + line_style(s.colour) +
                      " title " + gnuplot_quote(s.label));
  }
  bands.insert(bands.end(), lines.begin(), lines.end());
  figure.script = script.str() + plot_command("plot", lines.empty() ? lines : bands);
  return figure;
}

GnuplotFigure box_figure(const Labels& labels, const std::vector<BoxSeries>& series) {
  GnuplotFigure figure;
  bool positive = true;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const BoxSeries& s : series)
    for (double v : s.values) {
      positive = positive && v > 0;
      low = std::min(low, v);
      high = std::max(high, v);
    }
  std::ostringstream script = numbers();
  script << gnuplot_preamble(900, 520) << axes(labels);
  // A range fitted to the values, so that boxes of close values do not shrink to lines.
  if (positive) {
    script << "set logscale y\n";
    if (low < high)
      script << "set yrange [" << low / std::pow(high / low, 0.1) << ":"
             << high * std::pow(high / low, 0.1) << "]\n";
  } else if (low < high) {
    script << "set yrange [" << low - 0.1 * (high - low) << ":" << high + 0.1 * (high - low)
           << "]\n";
  }
  script << "set format y '%g'\nset style fill solid 0.35 border -1\n"
         << "set style boxplot outliers pointtype 7\nset boxwidth 0.5\nunset key\n"
         << "set xrange [0.3:" << static_cast<double>(series.size()) + 0.7 << "]\nset xtics (";
  for (std::size_t i = 0; i < series.size(); ++i)
    script << (i ? ", " : "") << gnuplot_quote(series[i].label) << ' ' << i + 1;
  script << ") rotate by -30 left\n";
  std::vector<std::string> items;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::ostringstream data = numbers();
    for (double v : series[i].values) data << v << '\n';
    figure.data_files.emplace_back(data_name(i), data.str());
    items.push_back(gnuplot_quote(data_name(i)) + " using (" + std::to_string(i + 1) +
                    "):1 with boxplot " + line_style(series[i].colour, "lw 1.5") + " fc rgb " +
                    gnuplot_quote(series[i].colour) + " title " + gnuplot_quote(series[i].label));
  }
  figure.script = script.str() + plot_command("plot", items);
  return figure;
}

FlightTrace thin_trace(const FlightTrace& trace, std::size_t max_points) {
  const std::size_t n = trace.t.size();
  const std::size_t stride =
      std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
  FlightTrace out = trace;
  std::vector<std::vector<double>*> columns = {
      &out.t,     &out.u1,  &out.u2,    &out.u3,      &out.u4,      &out.phi,
      &out.theta, &out.psi, &out.phi_c, &out.theta_c, &out.psi_ref, &out.x,
      &out.y,     &out.z,   &out.x_ref, &out.y_ref,   &out.z_ref};
  for (std::vector<double>* column : columns) {
    std::vector<double> kept;
    for (std::size_t i = 0; i < column->size(); i += stride) kept.push_back((*column)[i]);
    if (!column->empty() && (column->size() - 1) % stride != 0) kept.push_back(column->back());
    *column = std::move(kept);
  }
  return out;
}

GnuplotFigure inputs_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  GnuplotFigure figure = flight_figure_base(series);
  figure.script = gnuplot_preamble(1100, 800) + "set xlabel 'time t (s)'\n" +
                  panel_grid(2, 2, title, 0.13) + "set title 'u1, total thrust'\n" +
                  trace_panel(series, "u1 (N)", kU1, 0, true) + "set title 'u2, roll input'\n" +
                  trace_panel(series, "u2 (N)", kU2, 0, false) + "set title 'u3, pitch input'\n" +
                  trace_panel(series, "u3 (N)", kU3, 0, false) + "set title 'u4, yaw moment'\n" +
                  trace_panel(series, "u4 (N m)", kU4, 0, false) + "unset multiplot\n";
  return figure;
}

GnuplotFigure attitude_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  GnuplotFigure figure = flight_figure_base(series);
  figure.script = gnuplot_preamble(1100, 960) + "set xlabel 'time t (s)'\n" +
                  panel_grid(3, 1, title, 0.1) +
                  "set title 'roll phi (solid) and its command phi_d (dashed)'\n" +
                  trace_panel(series, "phi (rad)", kPhi, kPhiC, true) +
                  "set title 'pitch theta (solid) and its command theta_d (dashed)'\n" +
                  trace_panel(series, "theta (rad)", kTheta, kThetaC, false) +
                  "set title 'yaw psi (solid) and its prefiltered reference (dashed)'\n" +
                  trace_panel(series, "psi (rad)", kPsi, kPsiRef, false) + "unset multiplot\n";
  return figure;
}

GnuplotFigure path_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  GnuplotFigure figure = flight_figure_base(series);
  std::ostringstream script = numbers();
  // The 3D box above the legend's strip; a 3D plot clips a key placed outside its own area, so
  // the legend is a key-only 2D plot in the strip (its series are NaN, drawn in the same styles).
  script << gnuplot_preamble(1000, 820) << "set multiplot\nset origin 0, " << kKeyStrip
         << "\nset size 1, " << 1.0 - kKeyStrip << "\nset title " << gnuplot_quote(title)
         << "\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate parallel\n"
         << "set view 60, 35\nset ticslevel 0\nunset key\n";
  std::vector<std::pair<std::string, std::string>> lines;  // (style, title)
  std::vector<std::string> items;
  if (!series.empty()) {
    lines.emplace_back(line_style(kReferenceColour, "lw 2.5 dt 2"), "reference (prefiltered)");
    items.push_back(gnuplot_quote(data_name(0)) + " using " + std::to_string(kXRef) + ":" +
                    std::to_string(kYRef) + ":" + std::to_string(kZRef) + " with lines " +
                    lines.back().first + " notitle");
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    lines.emplace_back(line_style(series[i].colour, "lw 1.5"), series[i].label);
    items.push_back(gnuplot_quote(data_name(i)) + " using " + std::to_string(kX) + ":" +
                    std::to_string(kY) + ":" + std::to_string(kZ) + " with lines " +
                    lines.back().first + " notitle");
  }
  script << plot_command("splot", items);
  script << "set origin 0, 0\nset size 1, " << kKeyStrip
         << "\nunset title\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
         << "set xrange [0:1]\nset yrange [0:1]\n"
         << "set key center center horizontal samplen 3 width 1\n";
  std::vector<std::string> key;
  for (const auto& [style, label] : lines)
    key.push_back("NaN with lines " + style + " title " + gnuplot_quote(label));
  if (!key.empty()) script << plot_command("plot", key);
  figure.script = script.str() + "unset multiplot\n";
  return figure;
}

}  // namespace quadtune::reports
