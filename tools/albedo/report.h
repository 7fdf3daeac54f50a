// What `shadekit albedo` writes: the CSV (one row per case, fixed formatting, so the same
// run on the same renderer gives the same bytes), a summary table, and an SVG line plot
// (albedo against theta_v, one curve per parameter combination) written as plain text.
#pragma once
#include <string>
#include <vector>

#include "albedo/albedo.h"

namespace sk::albedo {

// Optional double-reference columns (--reference): the reference integrated with the fine
// rule (what the GPU computes, in double) and with a rule 4x finer in every direction. The CSV
// then also has the GPU's coarse and guard values and the two parts of the error.
struct ReferenceColumns {
  std::vector<double> same_rule, finer_rule;
};

struct Report {
  const Request* req = nullptr;
  std::vector<std::vector<double>> curves;  // combinations(req)
  std::vector<CaseResult> results;          // curve-major, theta_v fastest
  std::string renderer;
  const ReferenceColumns* reference = nullptr;
};

// "shininess=10" or "roughness=0.3 F0=1"; "" for a function without parameters.
std::string curve_label(const Request& req, const std::vector<double>& values);

std::string csv_text(const Report& r);
// Per curve: the largest albedo over theta_v, where, and its error; one line each.
std::string summary_text(const Report& r);
std::string svg_plot(const Report& r);

// Number formatting shared by the outputs: 9 significant digits, "nan", "inf".
std::string num(double v);

}  // namespace sk::albedo
