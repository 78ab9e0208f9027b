// Formatting of input errors as "file:line:column: key.path: message".
#include "common/errors.h"

namespace aquasim {

std::string FormatPlace(const SourceLocation& where) {
  // Appends rather than operator+ chains: GCC 12 warns falsely (-Wrestrict,
  // GCC bug 105329) on the latter.
  std::string text;
  text.append(where.file.empty() ? std::string("<input>") : where.file);
  if (where.line > 0) {
    text.append(":").append(std::to_string(where.line));
    text.append(":").append(std::to_string(where.column));
  }
  return text;
}

std::string FormatLocated(const SourceLocation& where, const std::string& key_path,
                          const std::string& message) {
  std::string text = FormatPlace(where);
  text.append(": ");
  if (!key_path.empty()) text.append(key_path).append(": ");
  text.append(message);
  return text;
}

InputError::InputError(SourceLocation where, std::string key_path, std::string message)
    : std::runtime_error(FormatLocated(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

InputErrors::InputErrors(std::vector<InputError> errors)
    : InputError(errors.front().where(), errors.front().key_path(), errors.front().message()),
      errors_(std::move(errors)) {
  for (const InputError& e : errors_) {
    if (!text_.empty()) text_ += '\n';
    text_.append(e.what());
  }
}

void PrintInputError(std::ostream& out, const InputError& e) {
  if (const auto* many = dynamic_cast<const InputErrors*>(&e)) {
    for (const InputError& one : many->errors()) out << "aquasim: error: " << one.what() << "\n";
    return;
  }
  out << "aquasim: error: " << e.what() << "\n";
}

}  // namespace aquasim
