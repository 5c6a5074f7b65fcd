// The report's page and figures in process (docs/reports.md): labelled ticks on every log axis, a
// convergence plot that ends at the budget and draws the runs themselves below five seeds, small
// multiples for the flight figures; a page whose first screen (the answers, then the headlines)
// comes before the contents, whose sections have anchors and collapse, and which holds no
// checking text; wide tables without their empty columns.

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "quadtune/reports/document.h"
#include "quadtune/reports/figures.h"
#include "quadtune/reports/html_writer.h"
#include "quadtune/reports/markdown_writer.h"
#include "quadtune/reports/tables.h"

namespace {

namespace r = quadtune::reports;

// The explicit tick values of "set <axis>tics (a, b, c)", empty when there is no list.
std::vector<double> tick_list(const std::string& script, const std::string& axis) {
  std::smatch m;
  if (!std::regex_search(script, m, std::regex("set " + axis + "tics \\(([^)]*)\\)"))) return {};
  std::vector<double> out;
  std::string list = m[1].str();
  for (std::size_t at = 0; at < list.size();) {
    std::size_t end = list.find(',', at);
    if (end == std::string::npos) end = list.size();
    out.push_back(std::stod(list.substr(at, end - at)));
    at = end + 1;
  }
  return out;
}

TEST(ReportFigures, ALogAxisInsideOneDecadeGetsLinearTicksWithLabels) {
  // 0.046 to 0.09: within a decade, so round steps inside the range, at least three.
  const std::string narrow = r::log_axis("y", 0.046, 0.09);
  EXPECT_NE(narrow.find("set logscale y"), std::string::npos);
  EXPECT_NE(narrow.find("set yrange [0.046:0.09]"), std::string::npos);
  const std::vector<double> ticks = tick_list(narrow, "y");
  ASSERT_GE(ticks.size(), 3u) << narrow;
  for (double t : ticks) {
    EXPECT_GE(t, 0.046);
    EXPECT_LE(t, 0.09);
  }
  // Around 1, the test-set J's single tick of an older report: now several.
  EXPECT_GE(tick_list(r::log_axis("y", 0.8, 1.3), "y").size(), 3u);
  // Two decades and more: gnuplot's decades with minor ticks, labelled with %g.
  const std::string wide = r::log_axis("x", 1.0, 200.0);
  EXPECT_TRUE(tick_list(wide, "x").empty());
  EXPECT_NE(wide.find("set format x '%g'"), std::string::npos);
  EXPECT_NE(wide.find("set mxtics 10"), std::string::npos);
}

r::RunHistory run(double end, std::vector<std::pair<double, double>> improvements) {
  r::RunHistory h;
  h.improvements = std::move(improvements);
  h.evaluations = end;
  return h;
}

TEST(ReportFigures, ConvergenceEndsAtTheBudgetAndDrawsTheRunsBelowFiveSeeds) {
  const std::vector<r::RunHistory> three = {run(200, {{1, 5.0}, {50, 1.0}}),
                                            run(200, {{1, 4.0}, {120, 0.5}}),
                                            run(200, {{1, 6.0}, {10, 2.0}})};
  r::BandSeries few{"pso", "#1f77b4", {{1, 4, 5, 6}, {200, 0.5, 1, 2}}, three};
  const r::GnuplotFigure figure = r::convergence_figure({"t", "x", "y"}, {few}, 200);
  EXPECT_NE(figure.script.find("set xrange [1:200]"), std::string::npos) << figure.script;
  ASSERT_EQ(figure.data_files.size(), 1u);
  // Each run its own data set (two blank lines apart), each to the run's end at 200.
  const std::string& data = figure.data_files[0].second;
  std::size_t sets = 0;
  for (std::size_t at = data.find("\n\n\n"); at != std::string::npos;
       at = data.find("\n\n\n", at + 1))
    ++sets;
  EXPECT_EQ(sets, 3u) << data;
  EXPECT_NE(data.find("200 0.5\n"), std::string::npos);
  EXPECT_EQ(figure.script.find("filledcurves"), std::string::npos);
  // Five runs: the median band.
  std::vector<r::RunHistory> five = three;
  five.push_back(three[0]);
  five.push_back(three[1]);
  r::BandSeries many{"pso", "#1f77b4", {{1, 4, 5, 6}, {200, 0.5, 1, 2}}, five};
  EXPECT_NE(r::convergence_figure({"t", "x", "y"}, {many}, 200).script.find("filledcurves"),
            std::string::npos);
}

r::FlightTrace trace() {
  r::FlightTrace t;
  for (int i = 0; i < 5; ++i) {
    for (auto* c : {&t.t, &t.u1, &t.u2, &t.u3, &t.u4, &t.phi, &t.theta, &t.psi, &t.phi_c,
                    &t.theta_c, &t.psi_ref, &t.x, &t.y, &t.z, &t.x_ref, &t.y_ref, &t.z_ref})
      c->push_back(0.1 * i);
  }
  return t;
}

TEST(ReportFigures, FlightFiguresAreSmallMultiplesOneRowPerSetOfGains) {
  const std::vector<r::FlightSeries> series = {{"pso", "#1f77b4", trace()},
                                               {"ga", "#d62728", trace()},
                                               {"cmaes", "#2ca02c", trace()},
                                               {"paper gains", "#000000", trace()}};
  const std::string inputs = r::inputs_figure("inputs", series).script;
  EXPECT_NE(inputs.find("set multiplot layout 4,4"), std::string::npos);
  // Every panel draws one series: 16 plots, each of one data file.
  EXPECT_EQ(std::count(inputs.begin(), inputs.end(), '\n') > 16, true);
  std::size_t plots = 0;
  for (std::size_t at = inputs.find("\nplot "); at != std::string::npos;
       at = inputs.find("\nplot ", at + 1))
    ++plots;
  EXPECT_EQ(plots, 16u);
  // The quantities title the top row, the gains label each row.
  EXPECT_NE(inputs.find("set title 'u1, thrust (N)'"), std::string::npos);
  EXPECT_NE(inputs.find("set ylabel 'ga'"), std::string::npos);
  EXPECT_NE(inputs.find("set ylabel 'paper gains'"), std::string::npos);
  const std::string attitude = r::attitude_figure("attitude", series).script;
  EXPECT_NE(attitude.find("set multiplot layout 4,3"), std::string::npos);
  const std::string path = r::path_figure("path", series).script;
  EXPECT_NE(path.find("set multiplot layout 2,2"), std::string::npos);
}

r::Document page() {
  r::Document doc;
  doc.title = "quadtune report: my campaign";
  doc.first.lead = {"24 runs of 4 optimizers on 2 problems."};
  doc.first.answers = {"Per problem.", {"problem", "best"}, {{"step", "pso"}}};
  doc.first.headlines = {"step: pso is lower."};
  doc.sections.push_back({2, "Across problems, nothing.", "across problems", {}, {}, {}});
  doc.sections.push_back({2, "pso leads", "problem step", {}, {}, {}});
  doc.sections.push_back({3, "pso has the lowest median", "step: accuracy", {"a note"}, {}, {}});
  doc.sections.push_back({3, "pso costs least", "step: cost", {}, {}, {}});
  doc.provenance = {{"host", "here"}};
  doc.config_json = "{}";
  return doc;
}

TEST(ReportPage, TheFirstScreenComesFirstThenTheContentsThenCollapsedSections) {
  const std::string html = r::render_html(page());
  EXPECT_NE(html.find("<title>quadtune report: my campaign</title>"), std::string::npos);
  const std::size_t answers = html.find("<table class=\"answers\">");
  const std::size_t headline = html.find("<li>step: pso is lower.</li>");
  const std::size_t contents = html.find("<nav class=\"contents\"");
  const std::size_t first_section = html.find("<h2 id=\"across-problems\">");
  ASSERT_NE(answers, std::string::npos);
  ASSERT_NE(headline, std::string::npos);
  ASSERT_NE(contents, std::string::npos);
  ASSERT_NE(first_section, std::string::npos);
  EXPECT_LT(answers, headline);
  EXPECT_LT(headline, contents);
  EXPECT_LT(contents, first_section);
  // Every section has an anchor the contents link to; those inside a problem collapse.
  for (const char* id : {"across-problems", "problem-step", "step-accuracy", "step-cost"})
    EXPECT_NE(html.find("<a href=\"#" + std::string(id) + "\">"), std::string::npos) << id;
  EXPECT_NE(html.find("<details id=\"step-accuracy\"><summary>pso has the lowest median (step: "
                      "accuracy)</summary>"),
            std::string::npos);
  EXPECT_NE(html.find("<a href=\"#step-accuracy\">accuracy</a>"), std::string::npos);
  // No checking text or script in the page: the browser test checks it from outside.
  EXPECT_EQ(html.find("Page check"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  const std::string md = r::render_markdown(page());
  EXPECT_LT(md.find("| step | pso |"), md.find("## Contents"));
  EXPECT_NE(md.find("  - [accuracy](#step-accuracy)"), std::string::npos);
  EXPECT_NE(md.find("<a id=\"step-accuracy\"></a>\n\n### pso has the lowest median"),
            std::string::npos);
}

TEST(ReportPage, AnchorsAreUniqueAcrossSectionsOfTheSameTopic) {
  r::Document doc = page();
  doc.sections.push_back({3, "again", "step: cost", {}, {}, {}});
  const std::vector<std::string> anchors = r::section_anchors(doc);
  EXPECT_EQ(anchors.back(), "step-cost-2");
}

TEST(ReportTables, ColumnsThatSayNothingInEveryRowAreLeftOutAndNamed) {
  r::Table t{"Effort.",
             {"optimizer", "step", "helix"},
             {{"pso", "effort 0.2", "no survivor"}, {"ga", "effort 0.3", "no survivor"}}};
  r::drop_empty_columns(t, {"no survivor"});
  EXPECT_EQ(t.header, (std::vector<std::string>{"optimizer", "step"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"ga", "effort 0.3"}));
  EXPECT_NE(t.caption.find("Left out, the same in every row: helix (no survivor)."),
            std::string::npos);
  // Rows that say nothing are left out and named too.
  r::Table rows{"Effort.",
                {"optimizer", "step", "helix"},
                {{"pso", "effort 0.2", "no survivor"},
                 {"ga", "no survivor", "no survivor"},
                 {"bat", "no survivor", "no survivor"}}};
  r::drop_empty_rows(rows, {"no survivor"});
  ASSERT_EQ(rows.rows.size(), 1u);
  EXPECT_EQ(rows.rows[0][0], "pso");
  EXPECT_NE(rows.caption.find("Rows left out, no survivor in every column: ga, bat."),
            std::string::npos);
  // A column with one number stays.
  r::Table kept{"", {"optimizer", "helix"}, {{"pso", "no survivor"}, {"ga", "effort 0.1"}}};
  r::drop_empty_columns(kept, {"no survivor"});
  EXPECT_EQ(kept.header.size(), 2u);
}

}  // namespace
