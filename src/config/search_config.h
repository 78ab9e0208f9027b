// The grammar of the `search` section, declared once (archive.h): a study
// that chooses its runs from the results of earlier ones instead of
// expanding a grid. `bisect` narrows a bracket of one parameter to the
// boundary of a criterion; `minimize` minimises a metric over a box of
// parameters under constraints (NLopt). The search parser (search_spec.h)
// reads the fixed keys through this declaration with the strict reader and
// the key-path mappings (parameters, start) itself; the JSON schema and the
// key reference are generated from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/archive.h"

namespace aquasim::config {

// A test of one run: its status, or a metric compared with a threshold.
struct CriterionConfig {
  std::string status;  // "ok": the run ended ok
  std::string metric;  // a run metric or a per-item metric (every item, or `item`)
  int item = -1;       // the item (move, leg) of a per-item metric; -1: every item
  double at_most = 0.0;
  double at_least = 0.0;

  template <class A>
  void Visit(A& a) {
    a.Keyword("status", status, {"ok"},
              {.doc = "ok: the criterion holds when the run ends ok (instead of a metric)"});
    a.Text("metric", metric,
           {.doc = "a metric of the model (docs/signals.md): a run metric, or a per-item one "
                   "(then every item must pass, unless `item` is given)"});
    a.Integer("item", item,
              {.doc = "the item (move, leg: 0-based) of a per-item metric (default: every item)",
               .min = 0,
               .max = 100000});
    a.Number("at_most", at_most,
             {.doc = "the criterion holds when the metric is at most this (NaN never holds)"});
    a.Number("at_least", at_least,
             {.doc = "the criterion holds when the metric is at least this (NaN never holds)"});
  }
};

struct BisectConfig {
  std::string parameter;
  std::vector<double> bracket;
  CriterionConfig accept;
  double tolerance = 0.0;
  int points_per_round = 1;

  template <class A>
  void Visit(A& a) {
    a.Text("parameter", parameter,
           {.doc = "the key path searched (a number, e.g. model.update_period)", .required = true});
    a.NumberList("bracket", bracket,
                 {.doc = "[low, high]: the criterion holds at one end and not at the other",
                  .required = true,
                  .min_items = 2,
                  .max_items = 2});
    a.Section("accept", accept,
              {.doc = "the criterion: `status: ok`, or a `metric` with `at_most` or `at_least`",
               .required = true});
    a.Number("tolerance", tolerance,
             {.doc = "width of the final bracket: the search ends when the accepted and the "
                     "rejected end are at most this apart (in the parameter's unit)",
              .required = true,
              .min = 0.0,
              .min_exclusive = true});
    a.Integer("points_per_round", points_per_round,
              {.doc = "points run together each round (k-section; 1: bisection; 0: as many as "
                      "-j gives threads). The points lie on one dyadic grid of the bracket, so "
                      "the answer does not depend on it for a criterion with one boundary",
               .min = 0,
               .max = 1024});
  }
};

struct MinimizeConfig {
  enum class Method { kCobyla, kSubplex, kNelderMead, kBobyqa };
  std::string metric;
  Method method = Method::kCobyla;
  int starts = 1;
  std::uint64_t seed = 0;
  int budget = 100;
  double tolerance = 1e-4;

  template <class A>
  void Visit(A& a) {
    a.Text("metric", metric, {.doc = "the run metric minimised", .required = true});
    a.KeyedMap("parameters", {.doc = "key path: [low, high], the box searched",
                              .required = true,
                              .values = KeyedValues::kInterval});
    a.KeyedMap("start", {.doc = "key path: value, the first start (default: the box's centre)",
                         .values = KeyedValues::kNumber});
    a.MappingList("constraints",
                  {.doc = "criteria every accepted point meets (as bisect's accept), e.g. "
                          "{metric: overshoot_percent, at_most: 0}"});
    a.Choice("method", method,
             {{Method::kCobyla, "cobyla"},
              {Method::kSubplex, "sbplx"},
              {Method::kNelderMead, "neldermead"},
              {Method::kBobyqa, "bobyqa"}},
             {.doc = "NLopt's derivative-free local method: cobyla (constraints natively), "
                     "sbplx and neldermead (constraints by NLopt's augmented Lagrangian), "
                     "bobyqa (no constraints)"});
    a.Integer("starts", starts,
              {.doc = "independent starts (the first at `start`, the others drawn from `seed`), "
                      "run in parallel",
               .min = 1,
               .max = 1024});
    a.Unsigned("seed", seed, {.doc = "seed of the starts after the first (SplitMix64)"});
    a.Integer("budget", budget,
              {.doc = "evaluations (runs) at most, per start", .min = 2, .max = 100000});
    a.Number("tolerance", tolerance,
             {.doc = "stop when a step changes every parameter by less than this fraction of "
                     "its box",
              .min = 0.0,
              .max = 1.0,
              .min_exclusive = true});
  }
};

struct SearchConfig {
  BisectConfig bisect;
  MinimizeConfig minimize;

  template <class A>
  void Visit(A& a) {
    a.OptionalSection("bisect", bisect,
                      {.doc = "narrow a bracket of one parameter to where a criterion stops "
                              "holding"});
    a.OptionalSection("minimize", minimize,
                      {.doc = "minimise a metric over a box of parameters under constraints"});
  }
};

}  // namespace aquasim::config
