// The OBJ loader path of `shadekit render --mesh F.obj` (render/obj_loader.h): the input's
// text checks (as load_obj reads a file), the strict line check, tinyobjloader, then the
// mesh build (vertex dedup, normals, tangents). A mesh that comes out must be drawable:
// indices in range, one normal and tangent per vertex; and every vertex position must be one
// that a "v" line says as strtod reads it (the strict check's reading), to float precision.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "common/source_file.h"
#include "fuzz_support.h"
#include "render/obj_loader.h"

namespace {

using P = std::array<float, 3>;

// The positions of the "v" lines, as strtod reads their first three numbers, sorted by x.
std::vector<P> v_lines(const std::string& text) {
  std::vector<P> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::vector<std::string> w;  // split at blanks and tabs, as the strict check splits
    for (std::size_t i = 0; i < line.size();) {
      std::size_t e = line.find_first_of(" \t", i);
      if (e == std::string::npos) e = line.size();
      if (e > i) w.push_back(line.substr(i, e - i));
      i = e + 1;
    }
    if (w.size() < 4 || w[0] != "v") continue;
    out.push_back({static_cast<float>(std::strtod(w[1].c_str(), nullptr)),
                   static_cast<float>(std::strtod(w[2].c_str(), nullptr)),
                   static_cast<float>(std::strtod(w[3].c_str(), nullptr))});
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool near(float a, float b) { return a == b || std::fabs(a - b) <= 1e-6f * std::max(1.0f, std::fabs(a)); }

bool said(const std::vector<P>& vs, const P& p) {
  const float tol = 1e-6f * std::max(1.0f, std::fabs(p[0]));
  auto lo = std::lower_bound(vs.begin(), vs.end(), P{p[0] - tol, -INFINITY, -INFINITY});
  for (auto it = lo; it != vs.end() && (*it)[0] <= p[0] + tol; ++it)
    if (near((*it)[0], p[0]) && near((*it)[1], p[1]) && near((*it)[2], p[2])) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (256u << 10)) return 0;
  std::string text(skfuzz::as_text(data, size));
  sk::Diagnostic err;
  if (!sk::check_source_text(text, "mesh.obj", &err)) {
    SKFUZZ_CHECK(!err.message.empty(), "check_source_text without a message");
    return 0;
  }
  auto mesh = sk::parse_obj(text, "mesh.obj", &err);
  if (!mesh) {
    SKFUZZ_CHECK(!err.message.empty() && err.file == "mesh.obj", "no mesh and no message");
    SKFUZZ_CHECK(err.line >= 0, sk::format_gcc(err));
    return 0;
  }
  const std::size_t n = mesh->vertex_count();
  SKFUZZ_CHECK(n > 0 && mesh->positions.size() == 3 * n, "positions");
  SKFUZZ_CHECK(mesh->normals.size() == 3 * n && mesh->tangents.size() == 3 * n, "normals/tangents per vertex");
  SKFUZZ_CHECK(!mesh->indices.empty(), "a mesh without indices");
  for (std::uint32_t i : mesh->indices) SKFUZZ_CHECK(i < n, "index out of range");
  std::vector<P> vs = v_lines(text);
  for (std::size_t k = 0; k < n; ++k) {
    P p{mesh->positions[3 * k], mesh->positions[3 * k + 1], mesh->positions[3 * k + 2]};
    SKFUZZ_CHECK(said(vs, p), "vertex " + std::to_string(k) + " is at a position no 'v' line gives");
  }
  return 0;
}
