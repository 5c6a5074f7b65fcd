#include "quadtune/reports/figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "quadtune/reports/statistics.h"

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

// A round step (1, 2 or 5 times a power of ten) near span / 5.
double round_step(double span) {
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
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

// The positive values' range of a set of curves, padded by a twentieth of a decade each way; a
// single value gets a range around it.
std::pair<double, double> padded_log_range(double low, double high) {
  if (!(low > 0) || !std::isfinite(high)) return {1.0, 10.0};
  if (high <= low) return {low / 1.5, low * 1.5};
  const double pad = std::pow(high / low, 0.05);
  return {low / pad, high * pad};
}

}  // namespace

std::string log_axis(const std::string& axis, double low, double high) {
  std::ostringstream s = numbers();
  s << "set logscale " << axis << "\nset " << axis << "range [" << low << ":" << high << "]\n"
    << "set format " << axis << " '%g'\n";
  // At least three labels: gnuplot's decades where the range holds three, else 1-2-5 (or every
  // digit) times the powers of ten inside it, else round linear steps (a range of less than a
  // factor of two or so).
  const auto decade_ticks = static_cast<int>(std::floor(std::log10(high) + 1e-12) -
                                             std::ceil(std::log10(low) - 1e-12) + 1);
  if (decade_ticks >= 3) {
    s << "set " << axis << "tics\nset m" << axis << "tics 10\n";
    return s.str();
  }
  std::vector<double> ticks;
  for (const std::vector<double>& mantissas :
       {std::vector<double>{1, 2, 5}, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    ticks.clear();
    for (int k = static_cast<int>(std::floor(std::log10(low))) - 1;
         k <= static_cast<int>(std::ceil(std::log10(high))); ++k)
      for (double m : mantissas) {
        const double v = m * std::pow(10.0, k);
        if (v >= low * (1 - 1e-12) && v <= high * (1 + 1e-12)) ticks.push_back(v);
      }
    if (ticks.size() >= 3) break;
  }
  if (ticks.size() < 3) {
    double step = round_step(high - low);
    for (int attempt = 0; attempt < 4; ++attempt, step /= 2.0) {
      ticks.clear();
      for (double v = std::ceil(low / step) * step; v <= high * (1 + 1e-12); v += step)
        if (v > 0) ticks.push_back(v);
      if (ticks.size() >= 3) break;
    }
  }
  s << "set " << axis << "tics (";
  for (std::size_t i = 0; i < ticks.size(); ++i) s << (i ? ", " : "") << ticks[i];
  s << ")\nunset m" << axis << "tics\n";
  return s.str();
}

std::string optimizer_colour(std::size_t index) {
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

GnuplotFigure ecdf_figure(const Labels& labels, const std::vector<EcdfSeries>& series, double x_min,
                          double x_max) {
  GnuplotFigure figure;
  std::ostringstream script = numbers();
  script << gnuplot_preamble(900, 480) << axes(labels) << log_axis("x", x_min, x_max)
         << "set yrange [0:1.02]\nset ytics 0.2\n";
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
         << "\nset yrange [0:1.02]\nset ytics 0.2\nunset key\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ProfilePanel& panel = panels[k];
    script << "set origin " << width * static_cast<double>(k) << ", " << kStrip << "\nset size "
           << width << ", " << 0.92 - kStrip << "\n"
           << axes(panel.labels)
           << (log_base == 2 && panel.x_max / panel.x_min >= 10.0
                   ? "set logscale x 2\nset xrange [" + std::to_string(panel.x_min) + ":" +
                         std::to_string(panel.x_max) + "]\nset format x '%g'\nset xtics\n"
                   : log_axis("x", panel.x_min, panel.x_max));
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

GnuplotFigure convergence_figure(const Labels& labels, const std::vector<BandSeries>& series,
                                 double budget) {
  GnuplotFigure figure;
  double low = std::numeric_limits<double>::infinity(), high = 0.0;
  std::vector<std::string> items;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const BandSeries& b = series[i];
    const std::string file = gnuplot_quote(data_name(i));
    std::ostringstream data = numbers();
    if (b.runs.size() < kBandSeeds) {
      // Each run's best-so-far J as steps from its first finite value to its last evaluation,
      // a blank line between runs; the legend names the optimizer once.
      for (const RunHistory& run : b.runs) {
        for (const auto& [evaluations, j] : run.improvements) {
          if (!(j > 0) || !std::isfinite(j)) continue;
          data << std::max(1.0, evaluations) << ' ' << j << '\n';
          low = std::min(low, j);
          high = std::max(high, j);
        }
        if (!run.improvements.empty() && run.improvements.back().second > 0)
          data << std::min(budget, std::max(1.0, run.evaluations)) << ' '
               << run.improvements.back().second << '\n';
        data << "\n\n";  // a new data set: no step joins two runs
      }
      figure.data_files.emplace_back(data_name(i), data.str());
      items.push_back(file + " using 1:2 with steps " + line_style(b.colour, "lw 1.5") + " title " +
                      gnuplot_quote(b.label));
      continue;
    }
    std::size_t rows = 0;
    for (const ConvergencePoint& p : b.points) {
      if (!(p.q1 > 0) || !std::isfinite(p.q3)) continue;  // a log axis shows positive J only
      data << p.evaluations << ' ' << p.q1 << ' ' << p.median << ' ' << p.q3 << '\n';
      low = std::min(low, p.q1);
      high = std::max(high, p.q3);
      ++rows;
    }
    if (rows == 0) continue;
    figure.data_files.emplace_back(data_name(i), data.str());
    items.push_back(file + " using 1:2:4 with filledcurves fc rgb " + gnuplot_quote(b.colour) +
                    " fs transparent solid 0.18 noborder notitle");
    items.push_back(file + " using 1:3 with lines " + line_style(b.colour) + " title " +
                    gnuplot_quote(b.label));
  }
  const auto [y_low, y_high] = padded_log_range(low, high);
  figure.script = gnuplot_preamble(900, 520) + axes(labels) +
                  log_axis("x", 1.0, std::max(2.0, budget)) + log_axis("y", y_low, y_high) +
                  plot_command("plot", items);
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
  if (positive && std::isfinite(low)) {
    const auto [y_low, y_high] = padded_log_range(low, high);
    script << log_axis("y", y_low, y_high);
  } else if (low < high) {
    script << "set yrange [" << low - 0.1 * (high - low) << ":" << high + 0.1 * (high - low)
           << "]\nset format y '%g'\n";
  }
  script << "set style fill solid 0.35 border -1\n"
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
    std::ostringstream position;
    position << '(' << i + 1 << ')';  // streamed (GCC 12 warns falsely on "(" + to_string(...))
    const std::string x = position.str();
    // Below kBandSeeds values a box says little: the values themselves, and a bar at the median.
    if (series[i].values.size() < kBandSeeds) {
      std::ostringstream median = numbers();
      median << "(" << static_cast<double>(i + 1) - 0.2 << "):(" << quantile(series[i].values, 0.5)
             << ")";
      items.push_back(gnuplot_quote(data_name(i)) + " using " + x + ":1 with points pt 7 ps 1.2 " +
                      line_style(series[i].colour, "") + " title " +
                      gnuplot_quote(series[i].label));
      items.push_back(gnuplot_quote(data_name(i)) + " every ::0::0 using " + median.str() +
                      ":(0.4):(0) with vectors nohead " + line_style(series[i].colour, "lw 3") +
                      " notitle");
      continue;
    }
    items.push_back(gnuplot_quote(data_name(i)) + " using " + x + ":1 with boxplot " +
                    line_style(series[i].colour, "lw 1.5") + " fc rgb " +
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

namespace {

// One quantity of a small-multiples figure: its column, the column of its command (0: none),
// its name and unit.
struct Quantity {
  int column, command;
  std::string name;
};

// Rows of panels, one row per series, a panel per quantity: each panel one series (and its
// command dashed, in grey). The quantities title the top row, the series label each row's first
// panel, and only the bottom row has the time axis's label, so that no label runs into a panel.
GnuplotFigure small_multiples(const std::string& title, const std::vector<FlightSeries>& series,
                              const std::vector<Quantity>& quantities) {
  GnuplotFigure figure = flight_figure_base(series);
  const int rows = static_cast<int>(std::max<std::size_t>(series.size(), 1));
  const int columns = static_cast<int>(quantities.size());
  const double height = 120.0 + 200.0 * rows;
  std::ostringstream script = numbers();
  script << gnuplot_preamble(1200, static_cast<int>(height)) << "unset key\nset format y '%g'\n"
         << "set multiplot layout " << rows << "," << columns << " title " << gnuplot_quote(title)
         << " margins 0.08, 0.99, " << 70.0 / height << ", " << 1.0 - 60.0 / height
         << " spacing 0.04, " << 45.0 / height << "\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string file = gnuplot_quote(data_name(i));
    for (std::size_t c = 0; c < quantities.size(); ++c) {
      const Quantity& q = quantities[c];
      script << "set title " << gnuplot_quote(i == 0 ? q.name : "") << "\nset ylabel "
             << gnuplot_quote(c == 0 ? series[i].label : "") << "\nset xlabel "
             << gnuplot_quote(i + 1 == series.size() ? "time t (s)" : "") << "\n";
      std::vector<std::string> items = {file + " using 1:" + std::to_string(q.column) +
                                        " with lines " + line_style(series[i].colour, "lw 1.2") +
                                        " notitle"};
      if (q.command > 0)
        items.push_back(file + " using 1:" + std::to_string(q.command) + " with lines " +
                        line_style(kReferenceColour, "lw 1 dt 2") + " notitle");
      script << plot_command("plot", items);
    }
  }
  if (series.empty()) script << plot_command("plot", {});
  figure.script = script.str() + "unset multiplot\n";
  return figure;
}

}  // namespace

GnuplotFigure inputs_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  return small_multiples(title, series,
                         {{kU1, 0, "u1, thrust (N)"},
                          {kU2, 0, "u2, roll (N)"},
                          {kU3, 0, "u3, pitch (N)"},
                          {kU4, 0, "u4, yaw (N m)"}});
}

GnuplotFigure attitude_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  return small_multiples(title + " (solid; command dashed grey)", series,
                         {{kPhi, kPhiC, "roll phi (rad)"},
                          {kTheta, kThetaC, "pitch theta (rad)"},
                          {kPsi, kPsiRef, "yaw psi (rad)"}});
}

GnuplotFigure path_figure(const std::string& title, const std::vector<FlightSeries>& series) {
  GnuplotFigure figure = flight_figure_base(series);
  const int panels = static_cast<int>(std::max<std::size_t>(series.size(), 1));
  const int columns = std::min(panels, 2);
  const int rows = (panels + columns - 1) / columns;
  std::ostringstream script = numbers();
  // One 3D panel per series, each with the prefiltered reference dashed grey.
  script << gnuplot_preamble(1100, 80 + 440 * rows) << "unset key\nset multiplot layout " << rows
         << "," << columns << " title " << gnuplot_quote(title + " (reference dashed grey)")
         << "\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate parallel\n"
         << "set view 60, 35\nset ticslevel 0\nset format x '%g'\nset format y '%g'\n"
         << "set format z '%g'\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string file = gnuplot_quote(data_name(i));
    script << "set title " << gnuplot_quote(series[i].label) << "\n";
    script << plot_command(
        "splot", {file + " using " + std::to_string(kXRef) + ":" + std::to_string(kYRef) + ":" +
                      std::to_string(kZRef) + " with lines " +
                      line_style(kReferenceColour, "lw 2 dt 2") + " notitle",
                  file + " using " + std::to_string(kX) + ":" + std::to_string(kY) + ":" +
                      std::to_string(kZ) + " with lines " + line_style(series[i].colour, "lw 1.5") +
                      " notitle"});
  }
  if (series.empty()) script << plot_command("plot", {});
  figure.script = script.str() + "unset multiplot\n";
  return figure;
}

}  // namespace quadtune::reports
