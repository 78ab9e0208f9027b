// The grammar of the `sweep` section, declared once (archive.h): the sweep
// parser (sweep.h) reads its structure and fixed keys through it with the
// strict reader, and the JSON schema and the key reference are generated
// from it. The content of the keyed mappings (the swept keys' values) is
// the parser's: lists of values and ranges, expanded on demand.
#pragma once

#include <cstdint>

#include "config/archive.h"

namespace aquasim::config {

struct RandomSweepConfig {
  enum class Method { kUniform, kLatinHypercube };
  int count = 1;
  std::uint64_t seed = 0;
  Method method = Method::kUniform;

  template <class A>
  void Visit(A& a) {
    a.Integer("count", count,
              {.doc = "number of draws (runs)", .required = true, .min = 1, .max = 10000000});
    a.Unsigned("seed", seed,
               {.doc = "seed of the draws (SplitMix64: the same draws on every platform)"});
    a.Choice("method", method,
             {{Method::kUniform, "uniform"}, {Method::kLatinHypercube, "latin_hypercube"}},
             {.doc = "uniform: independent draws; latin_hypercube: one draw in each of count "
                     "equal strata of every parameter"});
    a.KeyedMap("parameters", {.doc = "key path: [low, high], the interval each key is drawn from",
                              .required = true,
                              .values = KeyedValues::kInterval});
  }
};

struct SweepConfig {
  RandomSweepConfig random;

  template <class A>
  void Visit(A& a) {
    a.MappingList("cases",
                  {.doc = "a list of {key.path: value, ...} sets, one run each (a case may set "
                          "whole sections: command: {type: ...})"});
    a.KeyedMap("zip", {.doc = "key path: values; lists of equal length taken together, one run "
                              "per position"});
    a.KeyedMap("grid", {.doc = "key path: values; the Cartesian product, the last key fastest"});
    a.OptionalSection("random", random, {.doc = "seeded random draws of every parameter"});
  }
};

}  // namespace aquasim::config
