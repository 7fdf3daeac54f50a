#include <iostream>

#include "cli/commands.h"

namespace sk::cli {

void print_diagnostics(const std::vector<Diagnostic>& ds, Format f) {
  if (f != Format::Text) return;
  for (const auto& d : ds) std::cerr << format_gcc(d) << "\n";
}

}  // namespace sk::cli
