// YAML shape limits on the parser's event stream (see yaml_shape.h).
#include "config/yaml_shape.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "common/concat.h"
#include "common/errors.h"

namespace aquasim::config {
namespace {

// What an anchored node expands to.
struct Expansion {
  std::uint64_t nodes = 1;  // the node and everything below it, aliases expanded
  int height = 0;           // levels below it
};

class ShapeCheck final : public YAML::EventHandler {
 public:
  explicit ShapeCheck(std::string label) : label_(std::move(label)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      Fail(mark,
           "a second YAML document starts here (after '---' or '...'): an experiment file "
           "holds exactly one document");
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Leaf(mark, anchor, Expansion{});
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto open = std::find_if(open_.begin(), open_.end(),
                                   [&](const Open& node) { return node.anchor == anchor; });
    if (open != open_.end()) {
      Fail(mark, Concat({"the alias *", NameOf(anchor), " refers to the node it is inside (a ",
                         "recursive alias): YAML data must be a tree"}));
    }
    const auto found = anchored_.find(anchor);
    if (found == anchored_.end()) Fail(mark, "the referenced anchor is not defined");
    alias_nodes_ += found->second.nodes;
    if (alias_nodes_ > kMaxAliasNodes) {
      Fail(mark, Concat({"aliases expand the document by more than ",
                         std::to_string(kMaxAliasNodes), " nodes (the limit; a \"billion laughs\" ",
                         "file?): write the values out, or use fewer aliases"}));
    }
    Leaf(mark, YAML::NullAnchor, found->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string&) override {
    CheckTag(mark, tag);
    Leaf(mark, anchor, Expansion{});
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Begin(mark, tag, anchor);
  }
  void OnSequenceEnd() override { End(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Begin(mark, tag, anchor);
  }
  void OnMapEnd() override { End(); }
  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_name_ = name; }

 private:
  struct Open {
    YAML::anchor_t anchor;
    Expansion expansion;
  };

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& message) const {
    throw InputError(SourceLocation{label_, mark.line + 1, mark.column + 1}, "", message);
  }

  std::string NameOf(YAML::anchor_t anchor) const {
    const auto it = names_.find(anchor);
    return it == names_.end() ? std::string("?") : it->second;
  }

  // `?` is a plain node's tag and `!` a quoted scalar's; anything else was
  // written explicitly.
  void CheckTag(const YAML::Mark& mark, const std::string& tag) const {
    if (tag.empty() || tag == "?" || tag == "!") return;
    std::string shown = tag;
    const std::string core = "tag:yaml.org,2002:";
    if (shown.rfind(core, 0) == 0) shown = "!!" + shown.substr(core.size());
    Fail(mark, Concat({"explicit YAML tags (", shown, ") are not supported: a value's type is ",
                       "what it looks like (write 120 for a number, \"120\" for text)"}));
  }

  void NameAnchor(YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) names_[anchor] = pending_name_;
    pending_name_.clear();
  }

  // A node of `expansion` at the current depth, added to its parent.
  void Place(const YAML::Mark& mark, const Expansion& expansion) {
    nodes_ += expansion.nodes;
    if (nodes_ > kMaxYamlNodes) {
      Fail(mark,
           Concat({"more than ", std::to_string(kMaxYamlNodes), " YAML nodes (the limit): an ",
                   "experiment describes its runs; for many values use a sweep range (",
                   "linspace, logspace) or several files"}));
    }
    const int depth = static_cast<int>(open_.size()) + 1 + expansion.height;
    if (depth > kMaxYamlDepth) {
      Fail(mark, Concat({"nesting deeper than ", std::to_string(kMaxYamlDepth),
                         " levels: an experiment file's keys nest a few levels deep"}));
    }
    if (open_.empty()) return;
    Expansion& parent = open_.back().expansion;
    parent.nodes += expansion.nodes;
    parent.height = std::max(parent.height, expansion.height + 1);
  }

  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const Expansion& expansion) {
    NameAnchor(anchor);
    Place(mark, expansion);
    if (anchor != YAML::NullAnchor) anchored_[anchor] = expansion;
  }

  void Begin(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor) {
    CheckTag(mark, tag);
    NameAnchor(anchor);
    Place(mark, Expansion{});
    open_.push_back({anchor, Expansion{}});
  }

  void End() {
    const Open done = open_.back();
    open_.pop_back();
    // Begin counted the node itself in its parent; now its contents.
    if (!open_.empty()) {
      Expansion& parent = open_.back().expansion;
      parent.nodes += done.expansion.nodes - 1;
      parent.height = std::max(parent.height, done.expansion.height + 1);
    }
    if (done.anchor != YAML::NullAnchor) anchored_[done.anchor] = done.expansion;
  }

  std::string label_;
  int documents_ = 0;
  std::vector<Open> open_;
  std::map<YAML::anchor_t, Expansion> anchored_;
  std::map<YAML::anchor_t, std::string> names_;
  std::string pending_name_;
  std::uint64_t alias_nodes_ = 0;
  std::uint64_t nodes_ = 0;  // placed so far, aliases expanded
};

// yaml-cpp's "illegal map value" for a key longer than YAML's 1024
// characters says nothing of the key: find such a key on the error's line.
std::string ExplainSyntaxError(const std::string& text, const YAML::ParserException& e) {
  if (e.msg != YAML::ErrorMsg::MAP_VALUE || e.mark.line < 0) return "YAML syntax error: " + e.msg;
  std::istringstream lines(text);
  std::string line;
  for (int i = 0; i <= e.mark.line && std::getline(lines, line); ++i) {
  }
  const std::size_t colon = line.find(':');
  const std::size_t start = line.find_first_not_of(" -");
  if (colon != std::string::npos && start != std::string::npos && colon > start + 1024) {
    return Concat({"a key of ", std::to_string(colon - start),
                   " characters: YAML allows plain keys of at most 1024"});
  }
  return "YAML syntax error: " + e.msg;
}

}  // namespace

void CheckYamlShape(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  ShapeCheck check(label);
  try {
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{label, e.mark.line + 1, e.mark.column + 1}, "",
                     ExplainSyntaxError(text, e));
  }
}

}  // namespace aquasim::config
