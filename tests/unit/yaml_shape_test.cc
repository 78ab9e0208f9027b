// The shape limits of experiment YAML (yaml_shape.h) and the number-text
// checks (number_text.h): each limit is refused at the offending line and
// column, and what stays inside them is accepted.
#include "config/yaml_shape.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "common/errors.h"
#include "config/number_text.h"

namespace aquasim::config {
namespace {

InputError ShapeError(const std::string& text) {
  try {
    CheckYamlShape(text, "t.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError({}, "", "");
}

// `levels` levels of nine-fold aliases over a nine-element list: 9^(levels+1) nodes.
std::string Laughs(int levels) {
  std::string text = "a0: &a0 [l, l, l, l, l, l, l, l, l]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string level = std::to_string(i), below = std::to_string(i - 1);
    text.append("a").append(level).append(": &a").append(level).append(" [");
    for (int k = 0; k < 9; ++k) text.append(k ? ", *a" : "*a").append(below);
    text.append("]\n");
  }
  return text;
}

TEST(YamlShape, AliasesAreBoundedByTheNodesTheyAdd) {
  // Three levels add 9 + 81 + 729 = 819 copies of nine-element lists: in.
  CheckYamlShape(Laughs(3), "t.yaml");
  // Nine levels (387 million nodes) are refused at the alias that passes
  // the limit, quickly.
  const auto started = std::chrono::steady_clock::now();
  const InputError e = ShapeError(Laughs(9));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1.0);
  EXPECT_EQ(e.where().line, 5) << e.what();  // a4's aliases pass 10 000 nodes
  EXPECT_NE(e.message().find("more than 10000 nodes"), std::string::npos) << e.what();
}

TEST(YamlShape, RecursiveAliasesAreRefused) {
  for (const std::string text : {"a: &a [*a]\n", "a: &a {b: [1, {c: *a}]}\n"}) {
    const InputError e = ShapeError(text);
    EXPECT_EQ(e.where().line, 1) << e.what();
    EXPECT_NE(e.message().find("recursive alias"), std::string::npos) << e.what();
  }
  // An alias after its anchor closed is fine.
  CheckYamlShape("a: &a [1, 2]\nb: [*a, *a]\n", "t.yaml");
}

TEST(YamlShape, NestingIsLimitedAlsoThroughAliases) {
  const auto nested = [](int depth) {
    return "a: " + std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']') + "\n";
  };
  CheckYamlShape(nested(kMaxYamlDepth - 1), "t.yaml");  // the root map is a level
  EXPECT_NE(ShapeError(nested(kMaxYamlDepth)).message().find("nesting deeper than 64"),
            std::string::npos);
  EXPECT_NE(ShapeError(nested(5000)).message().find("nesting deeper than 64"), std::string::npos);
  // 40 levels under an anchor, used 40 levels down: 80 levels expanded.
  const std::string deep = "a: &a " + std::string(40, '[') + std::string(40, ']') +
                           "\nb: " + std::string(40, '[') + "*a" + std::string(40, ']') + "\n";
  EXPECT_NE(ShapeError(deep).message().find("nesting deeper"), std::string::npos);
}

TEST(YamlShape, OneDocumentAndNoExplicitTags) {
  const InputError second = ShapeError("a: 1\n---\nb: [\n");
  EXPECT_EQ(second.where().line, 2) << second.what();  // at its "---"
  EXPECT_NE(second.message().find("a second YAML document"), std::string::npos);
  CheckYamlShape("---\na: 1\n...\n", "t.yaml");  // one document, marked
  for (const std::string tag : {"!!str", "!!int", "!!float", "!custom", "!!map"}) {
    const InputError e = ShapeError("a: " + tag + " 1\n");
    EXPECT_NE(e.message().find("explicit YAML tags"), std::string::npos) << tag;
  }
  CheckYamlShape("a: '120'\nb: \"x\"\nc: 120\n", "t.yaml");  // quoting is not a tag
}

TEST(YamlShape, SyntaxErrorsKeepTheParsersMessageAndExplainLongKeys) {
  const InputError e = ShapeError("a: [1, 2\n");
  EXPECT_NE(e.message().find("YAML syntax error"), std::string::npos) << e.what();
  const InputError key = ShapeError(std::string(1100, 'k') + ": 1\n");
  EXPECT_NE(key.message().find("a key of 1100 characters"), std::string::npos) << key.what();
}

TEST(NumberText, DecimalNumbersPassOthersAreNamed) {
  for (const std::string ok : {"1", "-2.5", "+3e8", ".5", "5.", "1e-300", "4.9e-324", "0",
                               "0.0e-400", "1.7e308", "abc", "", "1_000"}) {
    EXPECT_EQ(NumberTextProblem(ok), "") << ok;
  }
  EXPECT_NE(NumberTextProblem("0x10").find("hexadecimal or octal"), std::string::npos);
  EXPECT_NE(NumberTextProblem("-0x4").find("hexadecimal or octal"), std::string::npos);
  EXPECT_NE(NumberTextProblem("0o17").find("hexadecimal or octal"), std::string::npos);
  EXPECT_NE(NumberTextProblem("1e400").find("overflows"), std::string::npos);
  EXPECT_NE(NumberTextProblem("-1e309").find("overflows"), std::string::npos);
  EXPECT_NE(NumberTextProblem("1e-400").find("underflows to 0"), std::string::npos);
}

}  // namespace
}  // namespace aquasim::config
