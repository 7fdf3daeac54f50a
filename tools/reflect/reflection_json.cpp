// The reflection JSON (docs/reflection.md; schema docs/reflection.schema.json). Key order is
// fixed and nothing in it depends on time or paths, so the same build writes the same bytes.
#include <nlohmann/json.hpp>

#include "reflect/reflection.h"

namespace sk {

namespace {

using json = nlohmann::ordered_json;

json variable(const ReflectedVariable& v) {
  json j = {{"name", v.name}, {"type", v.type}, {"array_size", v.array_size}};
  if (v.location) j["location"] = *v.location;
  return j;
}

json variables(const std::vector<ReflectedVariable>& vs) {
  json a = json::array();
  for (const auto& v : vs) a.push_back(variable(v));
  return a;
}

}  // namespace

std::string reflection_json(const ProgramReflection& r) {
  json j;
  j["schema"] = "shadekit-reflection/1";
  j["program"] = r.program;
  j["target"] = r.target.name();
  j["version"] = r.version_line;
  j["attributes"] = variables(r.attributes);
  json vy = json::array();
  for (const auto& v : r.varyings)
    vy.push_back({{"name", v.name}, {"type", v.type}, {"array_size", v.array_size},
                  {"read_by_fragment", v.read_by_fragment}});
  j["varyings"] = std::move(vy);
  j["outputs"] = variables(r.outputs);
  j["uniforms"] = variables(r.uniforms);
  json blocks = json::array();
  for (const auto& b : r.blocks) {
    json members = json::array();
    for (const auto& m : b.members)
      members.push_back({{"name", m.name}, {"type", m.type}, {"offset", m.offset}, {"size", m.size}, {"array_size", m.array_size},
                         {"array_stride", m.array_stride}, {"matrix_stride", m.matrix_stride},
                         {"row_major", m.row_major}});
    blocks.push_back({{"name", b.name}, {"layout", "std140"}, {"binding", b.binding},
                      {"binding_in_source", b.binding_in_source}, {"size", b.size}, {"buffer_size", b.buffer_size}, {"stages", b.stages},
                      {"members", std::move(members)}});
  }
  j["blocks"] = std::move(blocks);
  j["samplers"] = variables(r.samplers);
  json sel = json::array();
  for (const auto& s : r.selectors) {
    json values = json::array();
    for (const auto& [name, v] : s.values) values.push_back({{"name", name}, {"value", v}});
    sel.push_back({{"uniform", s.uniform}, {"values", std::move(values)}});
  }
  j["selectors"] = std::move(sel);
  json defs = json::array();
  for (const auto& [name, value] : r.defines) defs.push_back({{"name", name}, {"value", value}});
  j["defines"] = std::move(defs);
  j["validated_by"] = {{"glslang", r.glslang}, {"mesa", r.mesa.empty() ? json(nullptr) : json(r.mesa)}};
  return j.dump(2) + "\n";
}

}  // namespace sk
