// The macro table and #if expression evaluation the resolver needs to decide which
// #include lines are live (include guards, -D model selection, target macros).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sk {

class MacroTable {
 public:
  void define(std::string name, std::string value, bool function_like = false);
  void undefine(const std::string& name);
  bool defined(const std::string& name) const { return macros_.count(name) != 0; }
  const std::string* value(const std::string& name) const;  // null for undefined or fn-like
  // The object-like macros defined now, by name.
  std::vector<std::pair<std::string, std::string>> object_like() const;

  // Evaluates a #if/#elif expression: integers, defined X / defined(X), object-like macros
  // (expanded recursively), undefined identifiers as 0, and C's operators with their
  // precedence. Returns nullopt and sets *error on a malformed expression.
  std::optional<std::int64_t> evaluate(std::string_view expr, std::string* error) const;

 private:
  struct Macro {
    std::string value;
    bool function_like = false;
  };
  std::map<std::string, Macro> macros_;
};

// Splits "#  name  rest" into name and rest (rest trimmed); false if not a directive.
bool split_directive(std::string_view code, std::string_view* name, std::string_view* rest);

}  // namespace sk
