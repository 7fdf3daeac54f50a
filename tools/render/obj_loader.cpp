#include "render/obj_loader.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <glm/glm.hpp>

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string_view>
#include <tuple>
#include <vector>

#include "common/source_file.h"

namespace sk {

namespace {

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

bool is_number(std::string_view t) {
  // strtod reads hex ("0x10", "0x1p3") and skips leading white space ("\f1"); tinyobjloader
  // reads both as 0: not a number here.
  if (t.empty() || std::isspace(static_cast<unsigned char>(t[0])) || t.find_first_of("xX") != std::string_view::npos)
    return false;
  std::string s(t);
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  // Meshes hold floats: a value past FLT_MAX would be an infinite coordinate.
  return end && *end == '\0' && !s.empty() && errno != ERANGE && std::isfinite(v) && std::fabs(v) <= FLT_MAX;
}

bool is_index(std::string_view t) {
  if (t.empty() || std::isspace(static_cast<unsigned char>(t[0]))) return false;  // as is_number
  std::string s(t);
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  return end && *end == '\0' && !s.empty() && v != 0;
}

long index_of(std::string_view t) { return std::strtol(std::string(t).c_str(), nullptr, 10); }

// An index (1-based, or negative = relative to the end) refers to one of the `count`
// elements defined so far.
bool in_bounds(long i, long count) { return i > 0 ? i <= count : i >= -count; }  // -i overflows at LONG_MIN

// One face reference: i, i/j, i//k or i/j/k (negative = relative to the end).
bool is_face_ref(std::string_view t, int* parts, long counts[3], std::string* range_err) {
  std::vector<std::string_view> p;
  std::size_t b = 0;
  for (std::size_t i = 0; i <= t.size(); ++i)
    if (i == t.size() || t[i] == '/') {
      p.push_back(t.substr(b, i - b));
      b = i + 1;
    }
  if (p.size() > 3 || !is_index(p[0])) return false;
  if (p.size() >= 2 && !p[1].empty() && !is_index(p[1])) return false;
  if (p.size() == 2 && p[1].empty()) return false;  // "1/" is malformed
  if (p.size() == 3 && !is_index(p[2])) return false;
  *parts = static_cast<int>(p.size()) * 2 + (p.size() >= 2 && !p[1].empty() ? 1 : 0);
  static const char* what[3] = {"vertex", "texture coordinate", "normal"};
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!p[k].empty() && !in_bounds(index_of(p[k]), counts[k]) && range_err->empty())
      *range_err = fmt::format("face vertex '{}': {} index {} out of bounds ({} defined so far)", t, what[k],
                               index_of(p[k]), counts[k]);
  return true;
}

// The strict pass: every statement we render from is well formed; the rest is known.
bool check_lines(const std::string& text, const std::string& display, Diagnostic* err) {
  int line_no = 0;
  std::size_t pos = 0;
  int face_kind = -1;  // all faces of a file use the same reference form
  long counts[3] = {0, 0, 0};  // v, vt, vn defined so far
  auto fail = [&](std::string msg) {
    *err = {display, line_no, 0, Severity::Error, std::move(msg), "obj"};
    return false;
  };
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (std::size_t h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
    auto t = tokens(line);
    if (t.empty()) {
      if (nl == text.size()) break;
      continue;
    }
    std::string_view k = t[0];
    std::size_t n = t.size() - 1;
    if (k == "v" || k == "vn" || k == "vt") {
      bool count_ok = k == "v" ? (n == 3 || n == 4 || n == 6) : k == "vn" ? n == 3 : (n >= 1 && n <= 3);
      if (!count_ok)
        return fail(fmt::format("'{}' takes {} numbers, got {}", k,
                                k == "v" ? "3 (or 4, or 6 with a colour)" : k == "vn" ? "3" : "1 to 3", n));
      for (std::size_t i = 1; i < t.size(); ++i)
        if (!is_number(t[i])) return fail(fmt::format("'{}': '{}' is not a number", k, t[i]));
      ++counts[k == "v" ? 0 : k == "vt" ? 1 : 2];
    } else if (k == "f") {
      if (n < 3) return fail(fmt::format("a face needs at least 3 vertices, got {}", n));
      for (std::size_t i = 1; i < t.size(); ++i) {
        int kind = 0;
        std::string range_err;
        if (!is_face_ref(t[i], &kind, counts, &range_err))
          return fail(fmt::format("bad face vertex '{}' (expected v, v/vt, v//vn or v/vt/vn with "
                                  "nonzero indices)", t[i]));
        if (face_kind >= 0 && kind != face_kind)
          return fail(fmt::format("face vertex '{}' mixes reference forms within the file", t[i]));
        face_kind = kind;
        if (!range_err.empty()) return fail(range_err);
      }
    } else if (k == "o" || k == "g" || k == "s" || k == "usemtl" || k == "mtllib" || k == "l" ||
               k == "p" || k == "vp") {
      // Known and not rendered.
    } else {
      return fail(fmt::format("unknown statement '{}'", k));
    }
    if (nl == text.size()) break;
  }
  return true;
}

glm::vec3 any_perpendicular(glm::vec3 n) {
  glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  glm::vec3 t = glm::cross(n, a);
  float l = glm::length(t);
  return l > 0 ? t / l : glm::vec3(1, 0, 0);
}

}  // namespace

std::optional<Mesh> parse_obj(const std::string& text, const std::string& display, Diagnostic* err) {
  if (!check_lines(text, display, err)) return std::nullopt;
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, terr;
  std::istringstream in(text);
  tinyobj::MaterialReader* no_materials = nullptr;  // mtllib is not read
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &terr, &in, no_materials, true, false);
  if (!ok || !terr.empty()) {
    // tinyobjloader's messages say "line N": lift that into the diagnostic.
    std::string msg = terr.empty() ? "cannot parse the file" : terr;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    std::smatch m;
    int line = 0;
    if (std::regex_search(msg, m, std::regex("line:? (\\d+)"))) line = std::stoi(m[1]);
    if (auto p = msg.find('\n'); p != std::string::npos) msg = msg.substr(0, p);
    *err = {display, line, 0, Severity::Error, msg, "obj"};
    return std::nullopt;
  }
  Mesh mesh;
  bool have_normals = true;
  std::size_t nverts = attrib.vertices.size() / 3;
  for (const auto& s : shapes)
    for (const auto& idx : s.mesh.indices) {
      if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= nverts) {
        *err = {display, 0, 0, Severity::Error, "vertex index out of bounds", "obj"};
        return std::nullopt;
      }
      if (idx.normal_index < 0 || static_cast<std::size_t>(idx.normal_index) * 3 + 2 >= attrib.normals.size())
        have_normals = false;
    }
  // One output vertex per distinct (position, normal) pair; without normals, per position.
  std::map<std::pair<int, int>, std::uint32_t> seen;
  std::vector<int> position_of;  // output vertex -> position index
  for (const auto& s : shapes)
    for (const auto& idx : s.mesh.indices) {
      std::pair<int, int> key{idx.vertex_index, have_normals ? idx.normal_index : -1};
      auto [it, fresh] = seen.emplace(key, static_cast<std::uint32_t>(position_of.size()));
      if (fresh) {
        position_of.push_back(idx.vertex_index);
        for (int c = 0; c < 3; ++c) mesh.positions.push_back(attrib.vertices[3 * idx.vertex_index + c]);
        glm::vec3 n(0, 0, 0);
        if (have_normals) {
          for (int c = 0; c < 3; ++c) n[c] = attrib.normals[3 * idx.normal_index + c];
          float l = glm::length(n);
          n = l > 0 ? n / l : glm::vec3(0, 0, 1);
        }
        mesh.normals.insert(mesh.normals.end(), {n.x, n.y, n.z});
      }
      mesh.indices.push_back(it->second);
    }
  if (mesh.indices.empty()) {
    *err = {display, 0, 0, Severity::Error, "the file has no faces", "obj"};
    return std::nullopt;
  }
  auto pos = [&](std::uint32_t i) {
    return glm::vec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
  };
  if (!have_normals) {
    // Area-weighted face normals summed per position (one vertex per position here).
    std::vector<glm::vec3> acc(position_of.size(), glm::vec3(0));
    for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
      std::uint32_t a = mesh.indices[f], b = mesh.indices[f + 1], c = mesh.indices[f + 2];
      glm::vec3 fn = glm::cross(pos(b) - pos(a), pos(c) - pos(a));
      acc[a] += fn, acc[b] += fn, acc[c] += fn;
    }
    for (std::size_t v = 0; v < acc.size(); ++v) {
      float l = glm::length(acc[v]);
      glm::vec3 n = l > 0 ? acc[v] / l : glm::vec3(0, 0, 1);
      for (int c = 0; c < 3; ++c) mesh.normals[3 * v + c] = n[c];
    }
  }
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    glm::vec3 t = any_perpendicular({mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2]});
    mesh.tangents.insert(mesh.tangents.end(), {t.x, t.y, t.z});
  }
  return mesh;
}

std::optional<Mesh> load_obj(const std::filesystem::path& path, Diagnostic* err) {
  auto src = read_source(path, err);
  if (!src) return std::nullopt;
  return parse_obj(src->text, src->display, err);
}

}  // namespace sk
