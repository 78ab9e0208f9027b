// Searches against closed-form criteria and test functions of known optimum:
// the bisection converges to the known boundary within the tolerance in the
// predicted number of rounds, its answer was run and is on the accepted
// side, k-section gives the same answer; the NLopt minimisation finds the
// minimum of a quadratic with and without an active constraint, and
// retraces itself exactly given the same evaluations.
#include <gtest/gtest.h>

#include <cmath>

#include "search/bisection.h"
#include "search/minimization.h"
#include "search/search_plan.h"

namespace aquasim::search {
namespace {

// A layout with run metrics "f" and "g" and no items.
sim::MetricsLayout TestLayout() {
  sim::MetricsLayout layout;
  layout.run = {{"f", "1", "objective"}, {"g", "1", "constraint"}};
  layout.item_name = "item";
  return layout;
}

config::CriterionSpec AtMost(const std::string& metric, double threshold) {
  config::CriterionSpec criterion;
  criterion.kind = config::CriterionSpec::Kind::kAtMost;
  criterion.metric = metric;
  criterion.threshold = threshold;
  return criterion;
}

config::SearchSpec BisectSpec(double low, double high, double tolerance, double boundary) {
  config::SearchSpec spec;
  spec.kind = config::SearchSpec::Kind::kBisect;
  spec.parameters = {{"x", low, high, 0.0, {}}};
  // f = x: holds (f <= boundary) below the boundary.
  spec.accept = AtMost("f", boundary);
  spec.tolerance = tolerance;
  return spec;
}

struct Trace {
  SearchAnswer answer;
  std::vector<SearchRow> rows;
};

// Runs a search, evaluating each point with `f` (and `g`).
template <class F, class G>
Trace Drive(Search& search, F f, G g) {
  Trace trace;
  for (int round = 0; round < 10000; ++round) {
    const std::vector<Point> points = search.NextRound();
    if (points.empty()) break;
    std::vector<Evaluation> evaluations;
    for (const Point& x : points) {
      Evaluation e;
      e.run.push_back(f(x));
      e.run.push_back(g(x));
      evaluations.push_back(e);
    }
    for (SearchRow& row : search.Report(evaluations)) trace.rows.push_back(row);
  }
  trace.answer = search.Answer();
  return trace;
}

TEST(Bisection, ConvergesToTheBoundaryInThePredictedRounds) {
  const double boundary = 0.3137;
  const config::SearchSpec spec = BisectSpec(0.0, 1.0, 1e-3, boundary);
  const sim::MetricsLayout layout = TestLayout();
  Bisection bisection(spec, layout, 1);
  // 2^10 cells of 1/1024 <= 1e-3: round 0 (both ends), then 10 halvings.
  ASSERT_EQ(bisection.levels(), 10);
  const Trace trace = Drive(
      bisection, [](const Point& x) { return x[0]; }, [](const Point&) { return 0.0; });
  ASSERT_TRUE(trace.answer.found) << trace.answer.outcome;
  EXPECT_EQ(trace.answer.rounds, 11);
  EXPECT_EQ(trace.answer.evaluations, 12);
  EXPECT_EQ(WorstCase(spec, 1).runs, 12u);
  // The answer is on the accepted side, within one cell of the boundary.
  EXPECT_LE(trace.answer.values[0], boundary);
  EXPECT_GT(trace.answer.values[0] + 1.0 / 1024.0, boundary);
  EXPECT_LE(trace.answer.high - trace.answer.low, spec.tolerance);
  EXPECT_DOUBLE_EQ(trace.answer.low, trace.answer.values[0]);
  // The answer is a point that was run, and accepted.
  const SearchRow& answered = trace.rows.at(static_cast<std::size_t>(trace.answer.evaluation));
  EXPECT_EQ(answered.values[0], trace.answer.values[0]);
  EXPECT_TRUE(answered.accepted);
}

TEST(Bisection, KSectionGivesTheSameAnswerInFewerRounds) {
  const config::SearchSpec spec = BisectSpec(2.0, 7.0, 0.01, 5.55);
  const sim::MetricsLayout layout = TestLayout();
  Bisection one(spec, layout, 1);
  const Trace reference = Drive(
      one, [](const Point& x) { return x[0]; }, [](const Point&) { return 0.0; });
  for (const int k : {2, 3, 7}) {
    Bisection bisection(spec, layout, k);
    const Trace trace = Drive(
        bisection, [](const Point& x) { return x[0]; }, [](const Point&) { return 0.0; });
    ASSERT_TRUE(trace.answer.found);
    EXPECT_EQ(trace.answer.values, reference.answer.values) << "k = " << k;
    EXPECT_EQ(trace.answer.high, reference.answer.high) << "k = " << k;
    EXPECT_LT(trace.answer.rounds, reference.answer.rounds) << "k = " << k;
    EXPECT_LE(static_cast<std::uint64_t>(trace.answer.evaluations), WorstCase(spec, k).runs);
    EXPECT_LE(trace.answer.rounds, WorstCase(spec, k).rounds);
  }
}

TEST(Bisection, TheAcceptedEndMayBeTheHighOne) {
  // f = -x <= -0.6: holds above 0.6.
  config::SearchSpec spec = BisectSpec(0.0, 1.0, 1e-4, -0.6);
  const sim::MetricsLayout layout = TestLayout();
  Bisection bisection(spec, layout, 1);
  const Trace trace = Drive(
      bisection, [](const Point& x) { return -x[0]; }, [](const Point&) { return 0.0; });
  ASSERT_TRUE(trace.answer.found);
  EXPECT_GE(trace.answer.values[0], 0.6);
  EXPECT_LT(trace.answer.values[0] - 0.6, 1e-4);
  EXPECT_DOUBLE_EQ(trace.answer.high, trace.answer.values[0]);
}

TEST(Bisection, ACriterionThatHoldsAtBothEndsHasNoAnswer) {
  const config::SearchSpec spec = BisectSpec(0.0, 1.0, 1e-3, 5.0);
  const sim::MetricsLayout layout = TestLayout();
  Bisection bisection(spec, layout, 1);
  const Trace trace = Drive(
      bisection, [](const Point& x) { return x[0]; }, [](const Point&) { return 0.0; });
  EXPECT_FALSE(trace.answer.found);
  EXPECT_EQ(trace.answer.evaluations, 2);
  EXPECT_NE(trace.answer.outcome.find("holds at both ends"), std::string::npos);
}

TEST(Bisection, AFailedRunNeverMeetsAMetricCriterion) {
  const config::SearchSpec spec = BisectSpec(0.0, 1.0, 1e-3, 0.5);
  const sim::MetricsLayout layout = TestLayout();
  Bisection bisection(spec, layout, 1);
  bisection.NextRound();
  Evaluation ok, failed;
  ok.run.resize(2, 0.0);
  ok.run[0] = 0.1;
  failed.run = ok.run;
  failed.status = sim::RunStatus::kFailed;
  const std::vector<SearchRow> rows = bisection.Report({ok, failed});
  EXPECT_TRUE(rows[0].accepted);
  EXPECT_FALSE(rows[1].accepted);
}

config::SearchSpec MinimizeSpec() {
  config::SearchSpec spec;
  spec.kind = config::SearchSpec::Kind::kMinimize;
  spec.parameters = {{"x", -2.0, 2.0, 1.5, {}}, {"y", 0.0, 10.0, 9.0, {}}};
  spec.objective = "f";
  spec.config.budget = 400;
  spec.config.tolerance = 1e-6;
  return spec;
}

double Bowl(const Point& p) {
  return (p[0] - 0.3) * (p[0] - 0.3) + 0.01 * (p[1] - 7.0) * (p[1] - 7.0) + 1.0;
}

TEST(Minimization, FindsTheMinimumOfAQuadratic) {
  const sim::MetricsLayout layout = TestLayout();
  for (const auto method :
       {config::MinimizeConfig::Method::kCobyla, config::MinimizeConfig::Method::kSubplex,
        config::MinimizeConfig::Method::kNelderMead, config::MinimizeConfig::Method::kBobyqa}) {
    config::SearchSpec spec = MinimizeSpec();
    spec.config.method = method;
    Minimization minimization(spec, layout);
    const Trace trace = Drive(minimization, Bowl, [](const Point&) { return 0.0; });
    ASSERT_TRUE(trace.answer.found) << trace.answer.outcome;
    // A step tolerance of 1e-6 of the box: the minimiser within 1e-3 of it.
    EXPECT_NEAR(trace.answer.values[0], 0.3, 1e-3) << static_cast<int>(method);
    EXPECT_NEAR(trace.answer.values[1], 7.0, 1e-2) << static_cast<int>(method);
    EXPECT_NEAR(trace.answer.value, 1.0, 1e-6);
    EXPECT_LE(trace.answer.evaluations, spec.config.budget);
  }
}

TEST(Minimization, FindsTheMinimumOnAnActiveConstraint) {
  // min (x-0.3)^2 + 0.01 (y-7)^2 + 1 subject to g = x + 0.1 y <= 0.5 (the
  // unconstrained minimum has g = 1): on the constraint, 2(x - 0.3) = -L and
  // 0.02(y - 7) = -0.1 L give L = 0.5, x = 0.05, y = 4.5.
  const sim::MetricsLayout layout = TestLayout();
  config::SearchSpec spec = MinimizeSpec();
  spec.constraints = {AtMost("g", 0.5)};
  spec.constraints[0].path = "search.minimize.constraints[0]";
  for (const auto method :
       {config::MinimizeConfig::Method::kCobyla, config::MinimizeConfig::Method::kSubplex}) {
    spec.config.method = method;
    spec.config.budget = 2000;
    Minimization minimization(spec, layout);
    const Trace trace = Drive(minimization, Bowl, [](const Point& p) { return p[0] + 0.1 * p[1]; });
    ASSERT_TRUE(trace.answer.found) << trace.answer.outcome;
    EXPECT_NEAR(trace.answer.values[0], 0.05, 1e-3) << static_cast<int>(method);
    EXPECT_NEAR(trace.answer.values[1], 4.5, 1e-2) << static_cast<int>(method);
    EXPECT_LE(trace.answer.values[0] + 0.1 * trace.answer.values[1], 0.5);
  }
}

TEST(Minimization, StartsRetraceThemselvesGivenTheSameEvaluations) {
  const sim::MetricsLayout layout = TestLayout();
  config::SearchSpec spec = MinimizeSpec();
  spec.config.starts = 3;
  spec.config.seed = 7;
  spec.config.budget = 50;
  Minimization first(spec, layout), second(spec, layout);
  const Trace a = Drive(first, Bowl, [](const Point&) { return 0.0; });
  const Trace b = Drive(second, Bowl, [](const Point&) { return 0.0; });
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].values, b.rows[i].values);
    EXPECT_EQ(a.rows[i].start, b.rows[i].start);
  }
  // The first start at the given point, the others inside the box.
  EXPECT_EQ(a.rows[0].values, (Point{1.5, 9.0}));
  for (const SearchRow& row : a.rows) {
    EXPECT_GE(row.values[0], -2.0);
    EXPECT_LE(row.values[1], 10.0);
  }
}

TEST(Minimization, NoFeasiblePointIsNoAnswer) {
  const sim::MetricsLayout layout = TestLayout();
  config::SearchSpec spec = MinimizeSpec();
  spec.constraints = {AtMost("g", -1.0)};  // g = 0 everywhere
  spec.config.budget = 30;
  Minimization minimization(spec, layout);
  const Trace trace = Drive(minimization, Bowl, [](const Point&) { return 0.0; });
  EXPECT_FALSE(trace.answer.found);
  EXPECT_NE(trace.answer.outcome.find("no evaluated point met every constraint"),
            std::string::npos);
}

}  // namespace
}  // namespace aquasim::search
