// The scene build's outputs for people and engines: a programs table (stdout), scene-report.md
// and scene-manifest.json (program, materials, target, files, uniforms with reflected types).
#pragma once
#include <string>

#include "scene/scene_build.h"

namespace sk {

std::string report_table(const SceneBuild& b);     // text, for stdout
std::string report_markdown(const SceneBuild& b);  // DIR/scene-report.md
std::string scene_manifest_json(const SceneBuild& b);

}  // namespace sk
