// shadekit build --web DIR: a self-contained static viewer page of the package's GLSL ES
// variants (docs/web-viewer.md): index.html, viewer.js (tools/web/viewer.js, embedded in the
// binary) and variants.js, the 100es and 300es stages of every program with their line maps.
#pragma once
#include <string>

#include "build/output_folder.h"
#include "build/package_build.h"
#include "manifest/manifest.h"

namespace sk {

// The page's files (paths relative to the page's folder) for a build of m that has both the 100es and the 300es target. False with
// *err (one line) when a program lacks one of them. The bytes depend on the build alone.
// `specialized` (may be null): the build of web_specializations(b, m), whose programs the page
// offers for each uber-program's diffuse x specular pair.
bool web_viewer_files(const PackageBuild& b, const Manifest& m, const PackageBuild* specialized, OutputFiles* files,
                      std::string* err);

// For every uber-program of b (its fragment stage reads the selector uniforms), one program per
// diffuse x specular pair: the same sources with SK_DIFFUSE and SK_SPECULAR defined, named
// "<program>@<diffuse>-<specular>" (the selectors' numbers). m's other programs are left out.
Manifest web_specializations(const PackageBuild& b, const Manifest& m);

// The embedded page parts (web_assets.cpp, generated from viewer.html and viewer.js).
extern const char* const kWebViewerHtml;
extern const char* const kWebViewerJs;

}  // namespace sk
