// Formatting test outcomes: text lines, JSON, JUnit XML.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "run/function_test.h"

namespace sk::cli {

std::string format_outcome_text(const TestOutcome& r);
std::string outcomes_json(const std::vector<TestOutcome>& rs);
std::string outcomes_junit(const std::vector<TestOutcome>& rs);

// piglit .shader_test files as outcomes (tools/piglit).
std::vector<TestOutcome> run_piglit_files(const std::vector<std::filesystem::path>& files, const RunOptions& o);

}  // namespace sk::cli
