// Strict YAML reader: fills config structs through their Visit declaration.
//
// Every problem is an InputError naming file:line:column and the key path:
// YAML syntax, unknown keys (with a did-you-mean), duplicate keys, wrong
// types (a quoted "150" is a string, not a number), non-finite or
// out-of-range values, missing required keys. The reader also remembers the
// location of every key it read so that later semantic checks (a model's
// validate()) can point at the offending line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "common/errors.h"
#include "config/archive.h"
#include "config/provenance.h"

namespace aquasim::config {

class YamlReader final : public Archive {
 public:
  // `provenance` names the file (and the sweep entry) each key came from.
  // A `patch` reader fills only the keys present in `root` into structs that
  // already hold a complete configuration: absent sections and a variant's
  // absent `type` keep what the struct holds, and nothing is required.
  YamlReader(Provenance provenance, YAML::Node root, bool patch = false);

  // Reads the whole document into `root`, then rejects unknown root keys.
  // An error in one key or section does not stop the rest being read:
  // every error found (up to kMaxInputErrors) is thrown together, one
  // alone as itself, several as InputErrors (a section whose reading an
  // error stopped is not checked for unknown keys).
  template <class T>
  void ReadRoot(T& root) {
    try {
      root.Visit(*this);
      FinishContext();
    } catch (const InputError& e) {
      Collect(e);
    }
    ThrowCollected();
  }

  // The location of a key path, or of its nearest enclosing key.
  SourceLocation Locate(const std::string& key_path) const;

  AQUASIM_ARCHIVE_FIELDS(, override)
  // Keys the loader consumed before reading (sweep, extends) are known keys.
  void Extension(std::string_view name, const FieldDoc&) override { Lookup(name, false); }
  void Unsigned(std::string_view name, std::uint64_t& value, const UnsignedSpec& spec) override;
  // The shape only (a mapping, a non-empty list); the sweep parser reads them.
  void KeyedMap(std::string_view name, const KeyedMapSpec& spec) override;
  void MappingList(std::string_view name, const FieldDoc& doc) override;

 protected:
  void ReadBody(const std::function<void()>& body) override;
  bool BeginSection(std::string_view name, const FieldDoc& doc) override;
  bool BeginOptionalSection(std::string_view name, const FieldDoc& doc) override;
  bool VisitsOptional(std::string_view name, bool present) override;
  void EndSection() override;
  bool BeginVariant(std::string_view name, const FieldDoc& doc,
                    const std::vector<std::string>& types, std::string& selected) override;
  void BeginAlternative(std::string_view, const char*) override {}
  void EndAlternative() override {}
  void EndVariant() override;

 private:
  // One mapping being read: its node, key path and the keys declared so far.
  struct Context {
    YAML::Node map;  // null when the section is absent from the file
    std::string path;
    SourceLocation where;
    std::vector<std::string> declared;
    bool abandoned = false;  // an error stopped its reading: its keys are not checked
  };

  // The value of key `name` in the current mapping (declares the key);
  // an invalid node when absent. Errors if absent and required.
  YAML::Node Lookup(std::string_view name, bool required);
  std::string PathOf(std::string_view name) const;
  // Location of `node`, found at key path `path`.
  SourceLocation Where(const YAML::Node& node, const std::string& path) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const;
  double ReadNumber(const YAML::Node& node, const std::string& path, const NumberSpec& spec) const;
  std::string ReadKeyword(const YAML::Node& node, const std::string& path,
                          const std::vector<std::string>& choices) const;
  void PushContext(YAML::Node map, std::string path, SourceLocation where);
  // Rejects keys of the current mapping that nothing declared; pops it.
  void FinishContext();
  // Reads one key's value (or a section's body), keeping its error to
  // report with the others; false if it had one (a patch reader throws it).
  bool Leaf(const std::function<void()>& read);
  // Keeps an error to report with the others (up to kMaxInputErrors).
  void Collect(const InputError& e);
  void ThrowCollected() const;

  Provenance provenance_;
  bool patch_ = false;
  std::vector<Context> stack_;
  std::map<std::string, SourceLocation> locations_;
  std::vector<InputError> errors_;
};

// Levenshtein distance, for did-you-mean suggestions.
std::size_t EditDistance(std::string_view a, std::string_view b);
// The closest of `candidates` to `word`, or "" when none is close.
std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace aquasim::config
