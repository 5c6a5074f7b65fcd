#include "quadtune/reports/report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/benchmark_data.h"
#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/figures.h"
#include "quadtune/reports/findings.h"
#include "quadtune/reports/first_screen.h"
#include "quadtune/reports/flights.h"
#include "quadtune/reports/format.h"
#include "quadtune/reports/gnuplot.h"
#include "quadtune/reports/html_writer.h"
#include "quadtune/reports/markdown_writer.h"
#include "quadtune/reports/mo_analysis.h"
#include "quadtune/reports/mo_sections.h"
#include "quadtune/reports/profile_sets.h"
#include "quadtune/reports/robustness.h"
#include "quadtune/reports/robustness_sections.h"
#include "quadtune/reports/staging_dir.h"
#include "quadtune/reports/tables.h"
#include "quadtune/util/file_text.h"
#include "quadtune/util/join.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

// Refuses to replace a folder that is neither empty nor a report.
void check_replaceable(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir))
    throw std::invalid_argument("--out " + dir.string() + " exists and is not a directory");
  const bool empty = fs::directory_iterator(dir) == fs::directory_iterator();
  if (!empty && !fs::exists(dir / "index.html") && !fs::exists(dir / "report.md"))
    throw std::invalid_argument("--out " + dir.string() +
                                " holds files that are not a report; choose another directory");
}

class ReportBuilder {
 public:
  ReportBuilder(const CampaignData& data, const BenchmarkFile* bench,
                const FlightSimulator& simulator, const EvaluationTimer* timer,
                const ReportOptions& options, const fs::path& staging)
      : data_(data),
        bench_(bench),
        simulator_(simulator),
        options_{options.baseline, options.all_pairs, bench, timer},
        staging_(staging),
        gnuplot_(staging / ".gnuplot-work", options.gnuplot) {
    for (std::size_t i = 0; i < data.optimizers.size(); ++i)
      colours_[data.optimizers[i]] = optimizer_colour(i);
  }

  Document build() {
    Document doc;
    doc.title = "quadtune report: " +
                (data_.name.empty() ? fs::absolute(data_.directory).lexically_normal().string()
                                    : data_.name);
    // Multi-objective problems have their own part (reports/mo_sections.h); the rest is theirs.
    std::vector<std::string> single, multi;
    for (const std::string& problem : data_.problems)
      (is_multi_objective(data_, problem) ? multi : single).push_back(problem);
    std::vector<ProblemAnalysis> problems;
    for (const std::string& problem : single)
      problems.push_back(analyse_problem(data_, problem, options_));
    const std::optional<CrossProblemRanking> ranking = rank_across_problems(problems);
    for (const ProblemAnalysis& a : problems)
      if (std::optional<ProblemRobustness> r = analyse_robustness(data_, a.problem, a.baseline))
        robustness_.emplace(a.problem, std::move(*r));
    std::vector<const ProblemRobustness*> trained;
    for (const std::string& problem : data_.problems)
      if (const auto r = robustness_.find(problem);
          r != robustness_.end() && is_training_problem(problem))
        trained.push_back(&r->second);
    const std::optional<TrainingComparison> training = compare_training(data_, trained);

    doc.first.lead.push_back(std::to_string(data_.records.size()) + " runs of " +
                             std::to_string(data_.optimizers.size()) + " optimizers on " +
                             std::to_string(data_.problems.size()) +
                             (data_.problems.size() == 1 ? " problem" : " problems") + ", from " +
                             data_.directory.string() + ".");
    for (const std::string& warning : data_.warnings)
      doc.first.lead.push_back("Warning: " + warning);
    for (const ProblemAnalysis& a : problems)
      if (!a.below_reference.empty())
        doc.first.lead.push_back(
            "Below f_ref: " + std::to_string(a.below_reference.size()) + " run(s) on " + a.problem +
            " reached a J below its reference optimum f_ref = " +
            format_number(a.reference->f_ref, 10) + ", the best " +
            format_number(a.below_reference.front().j, 10) + " by " +
            a.below_reference.front().optimizer + "; update " + kReferenceOptimaFile +
            " (see the problem's fixed-target section).");
    doc.first.answers = answers_table(problems, robustness_);
    doc.first.headlines = headlines(problems, ranking, training);
    if (!multi.empty())
      doc.first.lead.push_back("Multi-objective problems (" + join_in_words(multi) +
                               ") have their own part: hypervolume, attainment surfaces and the "
                               "front's test set.");

    if (training) doc.sections.push_back(training_section(*training));
    if (problems.size() > 1) {
      Section across{2, ranking_finding(problems, ranking), "across problems", {}, {}, {}};
      if (ranking) {
        if (!significant(ranking->smallest_p))
          across.notes.push_back("Friedman's test over " + std::to_string(ranking->problems) +
                                 " problems cannot reach " + format_number(kSignificance) +
                                 ": its smallest p, with every problem ranking the optimizers "
                                 "alike, is " +
                                 format_p(ranking->smallest_p) + ".");
        across.tables.push_back(ranking_table(*ranking));
      }
      doc.sections.push_back(std::move(across));
      doc.sections.push_back(profiles(profile_set(data_, single, "all problems"), "all", 3));
    }
    for (const ProblemAnalysis& a : problems) add_problem(doc, a);
    // The rank-sum tests' baseline: --baseline where it ran, else the best by median hypervolume.
    for (const std::string& problem : multi)
      for (Section& s : multi_objective_sections(
               analyse_multi_objective(data_, problem, options_.baseline), colours_,
               [this](const GnuplotFigure&f, const std::string&name, const std::string&caption) {
                 return render(f, name, caption);
               }))
        doc.sections.push_back(std::move(s));
    doc.provenance = provenance();
    doc.config_json = data_.config.dump(2);
    return doc;
  }

  std::size_t figures() const { return figures_; }

 private:
  Figure render(const GnuplotFigure& figure, const std::string& name, const std::string& caption) {
    const std::string file = "figures/" + name + ".svg";
    gnuplot_.render(figure, staging_ / file);
    ++figures_;
    return {file, caption};
  }

  std::string colour(const std::string& optimizer) const { return colours_.at(optimizer); }

  void add_problem(Document& doc, const ProblemAnalysis& a) {
    const std::string p = slug(a.problem);
    doc.sections.push_back({2, problem_finding(a), "problem " + a.problem, {}, {}, {}});

    Section accuracy{3, accuracy_finding(a), a.problem + ": accuracy", {}, {accuracy_table(a)}, {}};
    doc.sections.push_back(std::move(accuracy));

    Section statistics{3, statistics_finding(a), a.problem + ": statistics", {}, {}, {}};
    if (!a.baseline.empty())
      statistics.notes.push_back("The baseline is " + a.baseline + ": " + a.baseline_reason +
                                 " (quadtune report --baseline NAME chooses another).");
    if (const std::string floor = a.floor.sentence("the optimizers' final J"); !floor.empty())
      statistics.notes.push_back(floor);
    if (!a.comparisons.empty()) statistics.tables.push_back(comparison_table(a));
    if (a.pairs) {
      if (const std::string floor = a.pairs->floor.sentence("any pair"); !floor.empty())
        statistics.notes.push_back("All pairs: " + floor);
      statistics.tables.push_back(pairwise_table(*a.pairs, "final J"));
    }
    doc.sections.push_back(std::move(statistics));

    Section cost{3, cost_finding(a), a.problem + ": cost", {}, {cost_table(a)}, {}};
    cost.notes.push_back(problem_cost_note(a.problem_costs));
    doc.sections.push_back(std::move(cost));

    Section target{3, target_finding(a), a.problem + ": fixed target", {}, {target_table(a)}, {}};
    for (const BelowReference& b : a.below_reference)
      target.notes.push_back("Below f_ref: " + b.optimizer + " with seed " +
                             std::to_string(b.seed) + " reached J = " + format_number(b.j, 10) +
                             ", under f_ref = " + format_number(a.reference->f_ref, 10) +
                             ". Update " + kReferenceOptimaFile + " with this run's J and gains (" +
                             format_point(b.x) +
                             ") and rebuild, so that later reports measure against it.");
    std::vector<EcdfSeries> by_evaluations, by_seconds;
    double min_seconds = a.max_seconds;
    for (const OptimizerResults* o : a.by_median()) {
      by_evaluations.push_back({o->optimizer, colour(o->optimizer), o->ecdf_evaluations});
      by_seconds.push_back({o->optimizer, colour(o->optimizer), o->ecdf_seconds});
      for (const EcdfPoint& point : o->ecdf_seconds)
        if (point.x > 0) min_seconds = std::min(min_seconds, point.x);
    }
    const std::string targets =
        "targets " + a.target_names.front() + " to " + a.target_names.back();
    const double budget = std::max({2.0, a.max_budget, a.max_evaluations});
    target.figures.push_back(
        render(ecdf_figure({a.problem + ": runtime ECDF over " + targets, "evaluations (log)",
                            "fraction of (run, target) pairs solved"},
                           by_evaluations, 1.0, budget),
               p + "-ecdf-evaluations",
               "Runtime ECDF on evaluations, aggregated over the four targets (COCO), up to the "
               "budget."));
    // A log axis needs a positive start: half the first hit, or a thousandth of the longest run.
    const double seconds_max = std::max(a.max_seconds, 1e-9);
    const double seconds_min =
        min_seconds > 0 && min_seconds <= seconds_max ? min_seconds / 2.0 : seconds_max / 1e3;
    const std::string seconds_axis =
        a.modelled_seconds ? "seconds (log): optimizer CPU + problem cost" : "wall time (s, log)";
    target.figures.push_back(
        render(ecdf_figure({a.problem + ": runtime ECDF over " + targets, seconds_axis,
                            "fraction of (run, target) pairs solved"},
                           by_seconds, seconds_min, seconds_max * 1.01),
               p + "-ecdf-seconds",
               a.modelled_seconds
                   ? "Runtime ECDF on seconds: each run's hits at its mean cost per evaluation, "
                     "the optimizer's own CPU time plus the problem's (see the cost section)."
                   : "Runtime ECDF on wall time (the records hold no cost), each run's hits at "
                     "its mean time per evaluation."));
    doc.sections.push_back(std::move(target));

    Section fixed_budget{3, budget_finding(a), a.problem + ": fixed budget", {}, {}, {}};
    std::vector<BandSeries> bands;
    std::vector<BoxSeries> boxes;
    for (const OptimizerResults* o : a.by_median()) {
      bands.push_back({o->optimizer, colour(o->optimizer), o->convergence, o->runs});
      boxes.push_back({o->optimizer, colour(o->optimizer), o->final_j});
    }
    const bool runs_drawn = a.seeds < kBandSeeds;
    fixed_budget.figures.push_back(render(
        convergence_figure(
            {a.problem + (runs_drawn ? ": best-so-far J of every run"
                                     : ": median best-so-far J with interquartile band"),
             "evaluations (log)", "best-so-far J (log)"},
            bands, budget),
        p + "-convergence",
        runs_drawn ? "Each run's best-so-far J (fewer than " + std::to_string(kBandSeeds) +
                         " seeds: the runs themselves, not a median band), up to the budget."
                   : "Median best-so-far J over seeds, shaded between the quartiles, up to the "
                     "budget."));
    fixed_budget.figures.push_back(render(
        box_figure({a.problem + ": final J over seeds", "optimizer (by median)", "final J"}, boxes),
        p + "-final-j",
        "Box plots of the final J over seeds (whiskers 1.5 IQR, outliers as dots)."));
    doc.sections.push_back(std::move(fixed_budget));
    doc.sections.push_back(profiles(profile_set(data_, {a.problem}, a.problem), p, 3));

    const ProblemFlights flights = fly_best_gains(a, simulator_, colours_, paper_flights_);
    Section nominal{3,
                    nominal_flights_finding(flights),
                    a.problem + ": the paper's trajectories, flown once, nominally",
                    {},
                    {},
                    {}};
    if (!flights.flown.empty()) nominal.tables.push_back(nominal_flights_table(flights));
    doc.sections.push_back(std::move(nominal));
    add_robustness(doc, a.problem, !flights.flown.empty());
    if (!flights.flown.empty()) doc.sections.push_back(paper_figures(a, flights));
  }

  // The problem's robustness part; for a quadrotor problem of an older campaign, one line.
  void add_robustness(Document& doc, const std::string& problem, bool quadrotor) {
    const auto it = robustness_.find(problem);
    if (it == robustness_.end()) {
      if (quadrotor) doc.sections.push_back(no_held_out_section(problem));
      return;
    }
    const ProblemRobustness& r = it->second;
    std::vector<Section> sections = robustness_sections(r);
    const std::vector<BoxSeries> boxes = test_j_boxes(r, colours_);
    std::string caption =
        "Box plots of the test-set J over seeds: each run's survivors' mean J over the "
        "trajectories (whiskers 1.5 IQR, outliers as dots)";
    std::size_t without = 0;
    for (const OptimizerRobustness& o : r.ranked)
      for (const std::optional<double>& j : o.mean_j) without += j ? 0 : 1;
    if (without > 0)
      caption += "; " + std::to_string(without) +
                 " run(s) with no survivor on some trajectory have no such J and are left out";
    if (boxes.empty())
      sections.front().notes.push_back(
          "No run has survivors on every test trajectory, so there "
          "is no box plot of test-set J.");
    else
      sections.front().figures.push_back(
          render(box_figure({problem + ": test-set J over seeds", "optimizer (rank order)",
                             "survivors' mean J on the test set"},
                            boxes),
                 slug(problem) + "-test-j", caption + "."));
    for (Section& s : sections) doc.sections.push_back(std::move(s));
  }

  // Data and performance profiles of one problem set, one panel per tolerance.
  Section profiles(const ProfileSet& set, const std::string& file_prefix, int level) {
    Section s{level, profile_finding(set), set.name + ": data and performance profiles", {}, {},
              {}};
    s.notes.push_back(
        "Moré and Wild's \"problem\" is here a (problem, seed) pair: each repetition of the "
        "campaign on a problem is one of the " +
        std::to_string(set.pairs.size()) +
        " pairs, and f_L is the best J any optimizer found on that pair. A run passes when "
        "f(x0) - f(x) >= (1 - tau)(f(x0) - f_L), x0 its first point and f(x) its best-so-far J. "
        "Data profiles (Moré & Wild 2009): the fraction of pairs passed within alpha simplex "
        "gradients, n + 1 evaluations each. Performance profiles (Dolan & Moré 2002): the fraction "
        "of pairs passed within r times the evaluations of the fastest optimizer on the pair; a "
        "failure lies at infinity and never counts.");
    double alpha_min = std::numeric_limits<double>::infinity(), alpha_max = 0.0, ratio_max = 1.0;
    for (const ProfileProblem& p : set.pairs)
      for (const auto& run : p.runs)
        if (run) {
          const double n1 = static_cast<double>(p.dimension + 1);
          alpha_min = std::min(alpha_min, 1.0 / n1);
          alpha_max = std::max(alpha_max, run->evaluations / n1);
        }
    if (!std::isfinite(alpha_min)) alpha_min = 0.5;
    alpha_max = std::max(alpha_max, 2.0 * alpha_min);
    for (const ConvergenceTimes& t : set.by_tolerance)
      for (std::size_t k = 0; k < set.solvers.size(); ++k)
        for (const EcdfPoint& point : performance_profile(t, k))
          ratio_max = std::max(ratio_max, point.x);
    std::vector<ProfilePanel> data_panels, performance_panels;
    for (const ConvergenceTimes& t : set.by_tolerance) {
      const std::string tau = "tau = " + format_tolerance(t.tau);
      ProfilePanel d{{tau, "alpha, simplex gradients (log)", "fraction of (problem, seed) pairs"},
                     {},
                     alpha_min / 1.5,
                     alpha_max * 1.05};
      ProfilePanel r{{tau, "performance ratio r (log2)", "fraction of (problem, seed) pairs"},
                     {},
                     1.0,
                     2.0 * ratio_max};
      for (std::size_t k = 0; k < set.solvers.size(); ++k) {
        d.series.push_back({set.solvers[k], colour(set.solvers[k]), data_profile(t, k)});
        r.series.push_back({set.solvers[k], colour(set.solvers[k]), performance_profile(t, k)});
      }
      data_panels.push_back(std::move(d));
      performance_panels.push_back(std::move(r));
    }
    s.figures.push_back(render(profile_figure(set.name + ": data profiles", data_panels, 10),
                               file_prefix + "-data-profiles",
                               "Data profiles d_s(alpha) at tau = 1e-1, 1e-3 and 1e-5."));
    s.figures.push_back(
        render(profile_figure(set.name + ": performance profiles", performance_panels, 2),
               file_prefix + "-performance-profiles",
               "Performance profiles rho_s(r) on evaluations at tau = 1e-1, 1e-3 and 1e-5, "
               "up to twice the largest ratio."));
    return s;
  }

  // The best three plus the paper's gains, each in its own row of panels (small multiples): a
  // campaign has up to 14 optimizers, and a row for each would make a figure several screens
  // tall. The table of the paper's trajectories still lists every optimizer on every trajectory.
  static constexpr std::size_t kPaperFigureOptimizers = 3;

  // The kPaperFigureOptimizers optimizers with the lowest J on `scenario` (a diverged flight
  // scores the penalty, so it comes last), best first, then the paper's gains.
  static std::vector<const FlownGains*> shown_on(const ProblemFlights& flights,
                                                 const std::string& scenario) {
    std::vector<const FlownGains*> optimizers;
    const FlownGains* paper = nullptr;
    for (const FlownGains& f : flights.flown) {
      if (f.paper)
        paper = &f;
      else
        optimizers.push_back(&f);
    }
    std::stable_sort(optimizers.begin(), optimizers.end(), [&](const auto* x, const auto* y) {
      return x->traces.at(scenario).j < y->traces.at(scenario).j;
    });
    if (optimizers.size() > kPaperFigureOptimizers) optimizers.resize(kPaperFigureOptimizers);
    if (paper) optimizers.push_back(paper);
    return optimizers;
  }

  Section paper_figures(const ProblemAnalysis& a, const ProblemFlights& flights) {
    Section s{3, paper_figures_finding(flights), a.problem + ": the paper's figures", {}, {}, {}};
    s.notes.push_back(
        "The best gains of the " + std::to_string(kPaperFigureOptimizers) +
        " optimizers with the lowest J on each trajectory, and the paper's gains (black) as the "
        "reference, flown on the paper's trajectories (Table II): control inputs as paper Fig. 3, "
        "6, 9, attitude against its commands as Fig. 4, 7, 10, and the 3D path against the "
        "reference as Fig. 5, 8, 11, one row or panel per set of gains. The table of the paper's "
        "trajectories, flown once, nominally, lists every optimizer.");
    const std::string p = slug(a.problem);
    for (const std::string& scenario : kPaperTrajectories) {
      std::vector<FlightSeries> series;
      std::vector<std::string> names;
      for (const FlownGains* f : shown_on(flights, scenario)) {
        const FlightTrace& trace = f->traces.at(scenario);
        const std::string label = trace.diverged ? f->label + " (diverged at " +
                                                       format_number(trace.failure_time, 3) + " s)"
                                                 : f->label;
        series.push_back({label, f->colour, trace});
        if (!f->paper) names.push_back(f->label);
      }
      std::string shown;
      for (std::size_t i = 0; i < names.size(); ++i) shown += (i ? ", " : "") + names[i];
      const std::string what = a.problem + " best gains on " + scenario;
      const std::string whose = " on " + scenario + ": " + shown + " and the paper's gains.";
      s.figures.push_back(render(inputs_figure("Control inputs, " + what, series),
                                 p + "-" + scenario + "-inputs", "Control inputs u1-u4" + whose));
      s.figures.push_back(render(attitude_figure("Attitude angles, " + what, series),
                                 p + "-" + scenario + "-attitude",
                                 "Attitude angles and their commands" + whose));
      s.figures.push_back(render(path_figure("3D path, " + what, series),
                                 p + "-" + scenario + "-path",
                                 "3D path against the prefiltered reference" + whose));
    }
    return s;
  }

  std::vector<std::pair<std::string, std::string>> provenance() const {
    const Provenance& p = data_.provenance;
    std::vector<std::pair<std::string, std::string>> out = {
        {"campaign directory", data_.directory.string()},
        {"git revision", p.version.empty() ? "not recorded" : p.version},
        {"host", p.host.empty() ? "not recorded" : p.host},
        {"campaign started", p.started.empty() ? "not recorded" : p.started},
        {"compiler", p.compiler.empty() ? "not recorded" : p.compiler},
        {"records", std::to_string(data_.records.size())}};
    if (bench_)
      out.emplace_back(
          "Google Benchmark file",
          bench_->path +
              (bench_->git_revision.empty() ? "" : " (git revision " + bench_->git_revision + ")"));
    return out;
  }

  const CampaignData& data_;
  const BenchmarkFile* bench_;
  const FlightSimulator& simulator_;
  AnalysisOptions options_;
  fs::path staging_;
  GnuplotRunner gnuplot_;
  std::map<std::string, std::string> colours_;
  std::map<std::string, FlightTrace> paper_flights_;
  std::map<std::string, ProblemRobustness> robustness_;  // the problems with held_out records
  std::size_t figures_ = 0;
};

}  // namespace

std::string ReportOptions::validate() const {
  if (campaign_dir.empty()) return "the campaign directory DIR is missing";
  if (gnuplot.empty()) return "the gnuplot executable is empty";
  return "";
}

fs::path ReportOptions::report_dir() const {
  return out_dir.empty() ? campaign_dir / "report" : out_dir;
}

ReportOutcome write_report(const ReportOptions& options, const FlightSimulator& simulator,
                           const EvaluationTimer* timer) {
  if (const std::string error = options.validate(); !error.empty())
    throw std::invalid_argument(error);
  const CampaignData data = load_campaign(options.campaign_dir);
  if (const std::string error = baseline_error(data, options.baseline); !error.empty())
    throw std::invalid_argument(error);
  std::optional<BenchmarkFile> bench;
  if (!options.bench_path.empty()) bench = load_benchmark_file(options.bench_path);
  const fs::path target = normal_target(options.report_dir());
  check_replaceable(target);

  fs::create_directories(target.parent_path());
  StagingDir staging(staging_path(target));
  fs::create_directories(staging.path() / "figures");
  ReportOutcome outcome;
  {
    ReportBuilder builder(data, bench ? &*bench : nullptr, simulator, timer, options,
                          staging.path());
    const Document doc = builder.build();
    write_file_text(staging.path() / "index.html", render_html(doc));
    write_file_text(staging.path() / "report.md", render_markdown(doc));
    outcome.figures = builder.figures();
  }  // the gnuplot work folder goes here
  staging.commit(target);
  outcome.index_html = target / "index.html";
  outcome.markdown = target / "report.md";
  outcome.warnings = data.warnings;
  return outcome;
}

}  // namespace quadtune::reports
