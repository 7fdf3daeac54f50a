// Wavefront OBJ files as meshes: v, vn, vt and f (v, v/vt, v//vn, v/vt/vn; polygons are
// triangulated), parsed by tinyobjloader after a strict line-by-line check of our own, so a
// malformed number, a bad face reference or an unknown statement is an error naming
// FILE:LINE (tinyobjloader alone would read "v 1 x 2" as 0 silently). Normals are computed
// (area-weighted, per position) when the file has none; tangents are any unit vector
// perpendicular to the normal (the bundled programs do not read them).
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "common/diagnostic.h"
#include "render/mesh.h"

namespace sk {

// Parses OBJ text; `display` names the file in diagnostics. Returns nullopt with *err set
// (file, line, message) on the first problem.
std::optional<Mesh> parse_obj(const std::string& text, const std::string& display, Diagnostic* err);

// Reads and parses a file (size and encoding checked as for shader sources).
std::optional<Mesh> load_obj(const std::filesystem::path& path, Diagnostic* err);

}  // namespace sk
