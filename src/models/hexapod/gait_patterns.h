// The named gait patterns (`joints.gait.pattern`; docs/model.md "Hexapod,
// the gait"): each a duty factor and the six legs' lift-off phases, legs
// 1-6 at 0°, 60°, ..., 300° around the body. A new pattern is one row of
// kGaitPatterns: the keyword, its documentation and the plan follow from
// it (besides these, `free` takes the duty factor and phases from the
// file).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace aquasim::hexapod {

struct GaitPattern {
  const char* name;
  const char* duty_text;         // the duty factor as the documentation writes it
  double duty_factor;            // β
  std::array<double, 6> phases;  // lift-off phase of legs 1-6 [cycles]
};

inline constexpr std::array<GaitPattern, 3> kGaitPatterns{{
    {"tripod", "1/2", 0.5, {0.0, 0.5, 0.0, 0.5, 0.0, 0.5}},
    {"ripple", "2/3", 2.0 / 3.0, {0.0, 1.0 / 3.0, 2.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0}},
    {"wave", "5/6", 5.0 / 6.0, {0.0, 1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0, 4.0 / 6.0, 5.0 / 6.0}},
}};

// The pattern named `name`, or null (`free`, or not a pattern).
inline const GaitPattern* FindGaitPattern(const std::string& name) {
  for (const GaitPattern& p : kGaitPatterns) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

// The keywords of `joints.gait.pattern`: the patterns', then "free".
inline std::vector<std::string> GaitPatternKeywords() {
  std::vector<std::string> keywords;
  for (const GaitPattern& p : kGaitPatterns) keywords.emplace_back(p.name);
  keywords.emplace_back("free");
  return keywords;
}

// The key's documentation: "tripod (duty factor 1/2), ripple (2/3), ...,
// or free (...)", made once.
inline const char* GaitPatternDoc() {
  static const std::string doc = [] {
    std::string text;
    for (const GaitPattern& p : kGaitPatterns) {
      text += std::string(p.name) + (text.empty() ? " (duty factor " : " (") + p.duty_text + "), ";
    }
    return text + "or free (give duty_factor and phases)";
  }();
  return doc.c_str();
}

}  // namespace aquasim::hexapod
