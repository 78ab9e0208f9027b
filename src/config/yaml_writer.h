// Writes the resolved configuration (every key, defaults filled in) as YAML
// from the Visit declaration. The text is stored in results files, hashed
// into run ids, and reads back into the same configuration. It is the text
// yaml-cpp's emitter gives (block maps indented by two, flow lists, text
// double-quoted), built directly: the emitter's per-scalar checks cost
// ~100 µs a run, more than a short simulation (tests compare the two).
#pragma once

#include <string>
#include <vector>

#include "config/archive.h"

namespace aquasim::config {

class YamlWriter final : public Archive {
 public:
  template <class T>
  static std::string Write(const T& root) {
    YamlWriter writer;
    T copy = root;
    copy.Visit(writer);
    return writer.out_ + "\n";
  }

  AQUASIM_ARCHIVE_FIELDS(, override)

 protected:
  bool BeginSection(std::string_view name, const FieldDoc& doc) override;
  void EndSection() override;
  bool BeginVariant(std::string_view name, const FieldDoc& doc,
                    const std::vector<std::string>& types, std::string& selected) override;
  void BeginAlternative(std::string_view, const char*) override {}
  void EndAlternative() override {}
  void EndVariant() override;

 private:
  // A new line at the current depth, "name:" on it.
  void Key(std::string_view name);
  void Entry(std::string_view name, std::string_view plain_value);
  void Open(std::string_view name);
  void Close();

  std::string out_;
  std::vector<bool> empty_;  // per open section: nothing written in it yet
};

}  // namespace aquasim::config
