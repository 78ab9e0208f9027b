// The one field-visiting declaration behind every configuration key.
//
// Each config or parameter struct declares its keys once, in a
// `template <class A> void Visit(A& a)` member that calls the methods below
// (Drake's `a->Visit(DRAKE_NVP(x))` pattern). Archives implement them:
// the strict YAML reader, the JSON-schema writer and the resolved-YAML writer.
// A key is therefore never described in two places by hand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace aquasim::config {

// Documentation of a key: what it is, its SI unit ("" when dimensionless).
struct FieldDoc {
  const char* doc = "";
  const char* unit = "";
  bool required = false;
};

// A real-valued key with its valid range (finite values only).
struct NumberSpec {
  const char* doc = "";
  const char* unit = "";
  bool required = false;
  std::optional<double> min{};
  std::optional<double> max{};
  bool min_exclusive = false;
  bool max_exclusive = false;
};

// An integer key with its valid range.
struct IntegerSpec {
  const char* doc = "";
  bool required = false;
  long long min = 0;
  long long max = 1000000000;
};

// A list of reals: bounds on its length and on every element.
struct NumberListSpec {
  const char* doc = "";
  const char* unit = "";
  bool required = false;
  std::size_t min_items = 0;
  std::size_t max_items = 1000000;
  std::optional<double> min{};
  std::optional<double> max{};
};

// A list of keywords, each one of `choices` (all keywords when empty).
struct KeywordListSpec {
  const char* doc = "";
  bool required = false;
  std::vector<std::string> choices{};
};

// A 64-bit unsigned key (a seed).
struct UnsignedSpec {
  const char* doc = "";
  bool required = false;
};

// What the values of a mapping from key paths are (the sweep's grammar):
// a list of values, or {linspace|logspace: [first, last, count]}; or an
// interval [low, high]; or one number.
enum class KeyedValues { kSweptValues, kInterval, kNumber };
struct KeyedMapSpec {
  const char* doc = "";
  bool required = false;
  KeyedValues values = KeyedValues::kSweptValues;
};

// The field methods, declared once: `AQUASIM_ARCHIVE_FIELDS(virtual, = 0)`
// in Archive, `AQUASIM_ARCHIVE_FIELDS(, override)` in each archive's class
// (the definitions are the archive's own).
#define AQUASIM_ARCHIVE_FIELDS(VIRTUAL, SPECIFIER)                                              \
  VIRTUAL void Number(std::string_view name, double& value, const NumberSpec& spec) SPECIFIER;  \
  VIRTUAL void Integer(std::string_view name, int& value, const IntegerSpec& spec) SPECIFIER;   \
  VIRTUAL void Boolean(std::string_view name, bool& value, const FieldDoc& doc) SPECIFIER;      \
  VIRTUAL void Text(std::string_view name, std::string& value, const FieldDoc& doc) SPECIFIER;  \
  VIRTUAL void Keyword(std::string_view name, std::string& value,                               \
                       const std::vector<std::string>& choices, const FieldDoc& doc) SPECIFIER; \
  VIRTUAL void NumberList(std::string_view name, std::vector<double>& value,                    \
                          const NumberListSpec& spec) SPECIFIER;                                \
  VIRTUAL void KeywordList(std::string_view name, std::vector<std::string>& value,              \
                           const KeywordListSpec& spec) SPECIFIER;

class Archive {
 public:
  virtual ~Archive() = default;

  AQUASIM_ARCHIVE_FIELDS(virtual, = 0)

  // A key whose content is not a config struct (`sweep`, `extends`): the
  // loader consumes it before the structs are read; the schema and key
  // reference describe it.
  virtual void Extension(std::string_view name, const FieldDoc& doc) {
    (void)name;
    (void)doc;
  }

  // A key whose content another part reads from its own declaration (the
  // sweep, sweep_config.h): the schema and key reference describe it with
  // T's declaration; for the other archives it is an Extension.
  template <class T>
  void Grammar(std::string_view name, const FieldDoc& doc) {
    if (!DescribesGrammars()) {
      Extension(name, doc);
      return;
    }
    T grammar{};
    Section(name, grammar, doc);
  }

  // The grammar's own kinds of keys, for the archives that read or describe
  // it: an unsigned 64-bit integer; a mapping from key paths to values whose
  // content the sweep parser reads (the archive checks its shape); a list of
  // such mappings; a section that may be absent (its required keys only
  // required when it is there).
  virtual void Unsigned(std::string_view name, std::uint64_t& value, const UnsignedSpec& spec) {
    (void)name;
    (void)value;
    (void)spec;
  }
  virtual void KeyedMap(std::string_view name, const KeyedMapSpec& spec) {
    (void)name;
    (void)spec;
  }
  virtual void MappingList(std::string_view name, const FieldDoc& doc) {
    (void)name;
    (void)doc;
  }
  template <class T>
  void OptionalSection(std::string_view name, T& section, const FieldDoc& doc) {
    if (BeginOptionalSection(name, doc)) {
      section.Visit(*this);
      EndSection();
    }
  }

  // A section, or a variant, that may be absent, held as std::optional:
  // read when the file has it, written only when it is set, described
  // always (so that adding one leaves every existing experiment's resolved
  // text, and so its run ids, as they were).
  template <class T>
  void OptionalSection(std::string_view name, std::optional<T>& section, const FieldDoc& doc) {
    if (!VisitsOptional(name, section.has_value())) return;
    if (!section) section.emplace();
    Section(name, *section, doc);
  }
  template <class... Ts>
  void OptionalVariant(std::string_view name, std::optional<std::variant<Ts...>>& value,
                       const FieldDoc& doc) {
    if (!VisitsOptional(name, value.has_value())) return;
    if (!value) value.emplace();
    Variant(name, *value, doc);
  }

  // An enum stored as one of the given keywords.
  template <class E>
  void Choice(std::string_view name, E& value,
              std::type_identity_t<std::initializer_list<std::pair<E, const char*>>> names,
              const FieldDoc& doc) {
    std::vector<std::string> choices;
    std::string text;
    for (const auto& [e, n] : names) {
      choices.emplace_back(n);
      if (e == value) text = n;
    }
    Keyword(name, text, choices, doc);
    for (const auto& [e, n] : names) {
      if (text == n) value = e;
    }
  }

  // A nested mapping whose keys `section.Visit(*this)` declares.
  template <class T>
  void Section(std::string_view name, T& section, const FieldDoc& doc) {
    if (BeginSection(name, doc)) {
      ReadBody([&] { section.Visit(*this); });
      EndSection();
    }
  }

  // A mapping whose `type` key selects one of the alternatives Ts; each
  // alternative names itself with `static constexpr const char* kType` and
  // documents itself with `kDoc`.
  template <class... Ts>
  void Variant(std::string_view name, std::variant<Ts...>& value, const FieldDoc& doc) {
    const std::vector<std::string> types{std::string(Ts::kType)...};
    std::string selected = types[value.index()];
    if (!BeginVariant(name, doc, types, selected)) return;
    if (VisitsAllAlternatives()) {
      (VisitDefaultAlternative<Ts>(), ...);
    } else {
      for (std::size_t i = 0; i < types.size(); ++i) {
        if (types[i] == selected && i != value.index()) {
          Emplace<0, Ts...>(value, i);
        }
      }
      ReadBody(
          [&] { std::visit([&](auto& alternative) { VisitAlternative(alternative); }, value); });
    }
    EndVariant();
  }

 protected:
  // The body of a section or variant (its keys): a reader may go on past
  // an error in it, to report several.
  virtual void ReadBody(const std::function<void()>& body) { body(); }
  // Returns false when the section is to be skipped.
  virtual bool BeginSection(std::string_view name, const FieldDoc& doc) = 0;
  // The same for a section that may be absent: skipped when it is.
  virtual bool BeginOptionalSection(std::string_view name, const FieldDoc& doc) {
    return BeginSection(name, doc);
  }
  // Whether an optional value (set or not: `present`) is visited: the
  // readers visit what the file has, the writers what is set, the
  // describing archives always.
  virtual bool VisitsOptional(std::string_view, bool present) {
    return present || DescribesGrammars();
  }
  // The schema and key-reference writers describe grammars (Grammar<T>).
  virtual bool DescribesGrammars() const { return false; }
  virtual void EndSection() = 0;
  // `selected` is in/out: the active type; a reader replaces it with the
  // type read from the file. Returns false when the variant is to be skipped.
  virtual bool BeginVariant(std::string_view name, const FieldDoc& doc,
                            const std::vector<std::string>& types, std::string& selected) = 0;
  virtual void BeginAlternative(std::string_view type, const char* doc) = 0;
  virtual void EndAlternative() = 0;
  virtual void EndVariant() = 0;
  // The schema writer visits every alternative; readers and writers only the
  // active one.
  virtual bool VisitsAllAlternatives() const { return false; }

 private:
  template <class T>
  void VisitDefaultAlternative() {
    T alternative{};
    VisitAlternative(alternative);
  }
  template <class T>
  void VisitAlternative(T& alternative) {
    BeginAlternative(T::kType, T::kDoc);
    alternative.Visit(*this);
    EndAlternative();
  }
  template <std::size_t I, class First, class... Rest, class V>
  static void Emplace(V& value, std::size_t index) {
    if (index == I) {
      value.template emplace<I>();
    } else if constexpr (sizeof...(Rest) > 0) {
      Emplace<I + 1, Rest...>(value, index);
    }
  }
};

}  // namespace aquasim::config
