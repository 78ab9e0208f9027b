// Limits on the shape of an experiment file's YAML, checked on the parser's
// event stream before any node tree is built or walked: one document only;
// nesting at most kMaxYamlDepth levels deep (aliases counted as expanded);
// aliases that expand the document by at most kMaxAliasNodes nodes in all
// (a "billion laughs" file of nine levels of nine-fold aliases is 600 bytes
// and 387 million nodes) and that never refer to the node they are inside;
// at most kMaxYamlNodes nodes in all (a flow list of a million scalars is
// 3 MB, and its node tree about 1 GB and many seconds to check);
// no explicit tags (`!!str 120`), so that a value's type is what it looks
// like: a plain scalar, or a quoted one (text). Every violation is an
// InputError at the offending line and column; YAML syntax errors keep the
// parser's message, with a plainer one for keys longer than YAML's 1024.
#pragma once

#include <cstdint>
#include <string>

namespace aquasim::config {

inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::uint64_t kMaxAliasNodes = 10000;
inline constexpr std::uint64_t kMaxYamlNodes = 100000;

// Throws InputError (located in `label`) when `text` breaks a limit above or
// is not valid YAML.
void CheckYamlShape(const std::string& text, const std::string& label);

}  // namespace aquasim::config
