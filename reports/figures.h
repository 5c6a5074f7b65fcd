#pragma once

// The report's figures as gnuplot scripts with their data (reports/gnuplot.h draws them): runtime
// ECDFs, convergence bands, box plots, and the seed paper's flight figures (control inputs,
// attitude against its commands, 3D path against the reference; paper Fig. 3-11). Every series
// carries its optimizer's colour, the same in every figure.

#include <array>
#include <string>
#include <vector>

#include "quadtune/reports/flight_traces.h"
#include "quadtune/reports/gnuplot.h"
#include "quadtune/reports/runtime_profiles.h"

namespace quadtune::reports {

// A fixed colour per optimizer, by its position in the campaign's list; the paper's gains are
// black and references grey.
std::string optimizer_colour(std::size_t index);
inline constexpr const char* kPaperColour = "#000000";
inline constexpr const char* kReferenceColour = "#7a7a7a";

struct Labels {
  std::string title, x, y;  // axis labels with their units
};

// The commands of a log axis ("x" or "y") over [low, high], low > 0, with labelled ticks: gnuplot's
// decades (with minor ticks) where the range spans a decade or more, else ticks at round linear
// steps, since a log axis inside one decade would have at most one label.
std::string log_axis(const std::string& axis, double low, double high);

struct EcdfSeries {
  std::string label, colour;
  std::vector<EcdfPoint> points;
};
// Step ECDFs on a log x axis from x_min to x_max.
GnuplotFigure ecdf_figure(const Labels& labels, const std::vector<EcdfSeries>& series, double x_min,
                          double x_max);

// One panel of a profile figure: its axes and range, and a step curve per optimizer.
struct ProfilePanel {
  Labels labels;
  std::vector<EcdfSeries> series;
  double x_min = 1.0, x_max = 10.0;
};
// Step profiles (data or performance profiles) in panels side by side on a log x axis of the
// given base, with one legend under them.
GnuplotFigure profile_figure(const std::string& title, const std::vector<ProfilePanel>& panels,
                             int log_base);

struct BandSeries {
  std::string label, colour;
  std::vector<ConvergencePoint> points;
  std::vector<RunHistory> runs;  // drawn themselves where there are fewer than kBandSeeds
};
// Below this many runs a median and its quartiles say little: the runs are drawn instead.
inline constexpr std::size_t kBandSeeds = 5;
// Median lines with interquartile bands (or, with fewer than kBandSeeds runs, each run's
// best-so-far J), log x from 1 to `budget` and log y.
GnuplotFigure convergence_figure(const Labels& labels, const std::vector<BandSeries>& series,
                                 double budget);

struct BoxSeries {
  std::string label, colour;
  std::vector<double> values;
};
// One box per optimizer (below kBandSeeds values, the values themselves and a bar at their
// median), log y where every value is positive.
GnuplotFigure box_figure(const Labels& labels, const std::vector<BoxSeries>& series);

// One optimizer's empirical attainment surfaces (reports/mo_analysis.h): its median as a line,
// the band between its 25% and 75% surfaces shaded.
struct AttainmentSeries {
  std::string label, colour;
  std::vector<std::array<double, 2>> best, median, worst;  // staircases, by the first objective
};
// The attainment surfaces in objective space, clipped to [x_min, x_max] x [y_min, y_max] (a
// surface that is not attained below y_max is drawn at it); log x where asked.
GnuplotFigure attainment_figure(const Labels& labels, const std::vector<AttainmentSeries>& series,
                                double x_min, double x_max, double y_min, double y_max, bool log_x);

struct FlightSeries {
  std::string label, colour;
  FlightTrace trace;  // already thinned for plotting (thin_trace)
};
// At most about max_points samples of a trace, evenly spaced, the last one kept.
FlightTrace thin_trace(const FlightTrace& trace, std::size_t max_points);

// Small multiples, one row (or, for the path, one panel) per series, so that a few sets of gains
// stay apart however they oscillate: the four inputs, the three angles each against its command,
// and the 3D path against the reference.
GnuplotFigure inputs_figure(const std::string& title, const std::vector<FlightSeries>& series);
GnuplotFigure attitude_figure(const std::string& title, const std::vector<FlightSeries>& series);
GnuplotFigure path_figure(const std::string& title, const std::vector<FlightSeries>& series);

}  // namespace quadtune::reports
