// The reference optima (configs/reference_optima.json, compiled in; reports/reference_optima.h):
// every built-in problem has one, its point reproduces its f_ref, the compiled-in text is the
// versioned file, a malformed file is refused, and `quadtune list` shows f_ref.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/reports/reference_optima.h"
#include "tests/cli_runner.h"

namespace quadtune {
namespace {

using reports::ReferenceOptima;
using reports::ReferenceOptimum;

TEST(ReferenceOptima, TheCompiledInTextIsTheVersionedFile) {
  const std::string file = testing::read_text(std::filesystem::path(QUADTUNE_SOURCE_DIR) /
                                              reports::kReferenceOptimaFile);
  EXPECT_EQ(nlohmann::json::parse(reports::reference_optima_json()), nlohmann::json::parse(file));
}

TEST(ReferenceOptima, EveryQuadrotorProblemsPointReproducesItsFref) {
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions()) {
    const std::optional<ReferenceOptimum> r = ReferenceOptima::builtin().find(d.name);
    ASSERT_TRUE(r) << d.name << " has no reference optimum";
    EXPECT_FALSE(r->analytic);
    // configs/reference_optima_search.json, or for robust:step its own search's config.
    EXPECT_NE(r->found_by.find("quadtune campaign configs/reference_optima_"), std::string::npos)
        << r->found_by;
    const Problem p = make_problem(d.name);
    ASSERT_EQ(r->x.size(), p.dimension()) << d.name;
    // The point lies in the box, and J there is f_ref (the campaign's record, recomputed).
    for (std::size_t i = 0; i < p.dimension(); ++i) {
      EXPECT_GE(r->x[i], p.lower[i]);
      EXPECT_LE(r->x[i], p.upper[i]);
    }
    EXPECT_NEAR(p.objective(r->x), r->f_ref, 1e-12 * r->f_ref) << d.name;
  }
}

TEST(ReferenceOptima, TestFunctionsHaveTheirAnalyticMinimumInEveryDimension) {
  for (const std::string& family : test_function_families())
    for (int n : {2, 7}) {
      const std::string name = family + ":" + std::to_string(n);
      const std::optional<ReferenceOptimum> r = ReferenceOptima::builtin().find(name);
      ASSERT_TRUE(r) << name;
      EXPECT_TRUE(r->analytic);
      EXPECT_EQ(r->family, family);
      EXPECT_EQ(r->f_ref, 0.0);
      ASSERT_EQ(r->x.size(), static_cast<std::size_t>(n));
      EXPECT_NEAR(make_problem(name).objective(r->x), 0.0, 1e-12) << name;
    }
  EXPECT_FALSE(ReferenceOptima::builtin().find("sphere"));
  EXPECT_FALSE(ReferenceOptima::builtin().find("sphere:x"));
  EXPECT_FALSE(ReferenceOptima::builtin().find("robust:helix"));
}

TEST(ReferenceOptima, AMalformedFileIsRefusedWithOneLine) {
  const auto refused = [](const std::string& text, const std::string& what) {
    try {
      ReferenceOptima::parse(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  refused("{", "not valid JSON");
  refused(R"({"problems": {}})", "\"test_functions\"");
  refused(R"({"problems": {"step": {"function_id": 1, "x": [1], "found_by": "x"}},
              "test_functions": {}})",
          "step has no \"f_ref\"");
  refused(R"({"problems": {"step": {"function_id": 1, "f_ref": "low", "x": [1], "found_by": "x"}},
              "test_functions": {}})",
          "\"f_ref\" is not a finite number");
  refused(R"({"problems": {}, "test_functions": {"sphere": {"function_id": 1.5, "f_ref": 0,
              "x_each": 0, "found_by": "analytic"}}})",
          "not an integer");
}

TEST(ReferenceOptima, ListShowsFrefForEveryProblem) {
  const testing::CliRun r = testing::run_quadtune_cli("list");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions()) {
    char text[64];
    std::snprintf(text, sizeof(text), "f_ref = %.10g",
                  ReferenceOptima::builtin().find(d.name)->f_ref);
    const std::size_t line = r.out.find("\n  " + d.name + " ");
    ASSERT_NE(line, std::string::npos) << d.name;
    EXPECT_NE(r.out.substr(line, r.out.find('\n', line + 1) - line).find(text), std::string::npos)
        << d.name << ": " << text;
  }
  EXPECT_NE(r.out.find("sphere:N"), std::string::npos);
  EXPECT_NE(r.out.find("f* = 0 at 0 (residual form); f_ref = 0"), std::string::npos);
}

}  // namespace
}  // namespace quadtune
