#include "api/convert.h"

namespace sk::api {

shadekit::Diagnostic to_public(const sk::Diagnostic& d, const std::string& strip_prefix) {
  shadekit::Diagnostic o;
  o.file = d.file;
  if (!strip_prefix.empty() && o.file.rfind(strip_prefix, 0) == 0) o.file.erase(0, strip_prefix.size());
  o.line = d.line;
  o.column = d.column;
  o.severity = d.severity == sk::Severity::Error     ? shadekit::Severity::Error
               : d.severity == sk::Severity::Warning ? shadekit::Severity::Warning
                                                     : shadekit::Severity::Note;
  o.message = d.message;
  o.origin = d.origin;
  return o;
}

namespace {

std::vector<shadekit::Reflection::Variable> variables(const std::vector<ReflectedVariable>& in) {
  std::vector<shadekit::Reflection::Variable> out;
  for (const auto& v : in) out.push_back({v.name, v.type, v.array_size, v.location.value_or(-1)});
  return out;
}

}  // namespace

shadekit::Reflection to_public(const sk::ProgramReflection& r) {
  shadekit::Reflection o;
  o.json = reflection_json(r);
  o.attributes = variables(r.attributes);
  o.outputs = variables(r.outputs);
  o.uniforms = variables(r.uniforms);
  o.samplers = variables(r.samplers);
  for (const auto& b : r.blocks) {
    shadekit::Reflection::Block ob{b.name, b.binding, b.size, b.buffer_size, {}};
    for (const auto& m : b.members)
      ob.members.push_back({m.name, m.type, m.offset, m.array_size, m.array_stride, m.matrix_stride});
    o.blocks.push_back(std::move(ob));
  }
  for (const auto& s : r.selectors) o.selectors.push_back({s.uniform, s.values});
  return o;
}

}  // namespace sk::api
