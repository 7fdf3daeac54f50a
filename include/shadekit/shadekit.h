// shadekit's run-time API (C++17, standard library types only): load a package (a
// manifest.toml on disk, or sources held in memory), build one program for one target, and
// read its stage sources, reflection and diagnostics. docs/api.md describes it.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadekit/export.h"

namespace shadekit {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  std::string file;  // display path or in-memory name; empty when the message has no file
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
  Severity severity = Severity::Error;
  std::string message;
  std::string origin;  // the stage that said it: input, manifest, resolve, glslang, mesa, ...
};

// "file:line:col: error: message", as the shadekit command prints it.
SHADEKIT_EXPORT std::string format_diagnostic(const Diagnostic& d);

using Defines = std::vector<std::pair<std::string, std::string>>;  // NAME, VALUE ("" for none)

struct BuildOptions {
  // Or-ed with the manifest's [build] keys, as `shadekit build --uniform-blocks --strip` does.
  bool uniform_blocks = false;
  bool strip = false;
  Defines defines;           // after the package's and the program's, like -D
  std::vector<std::string> include_dirs;  // after the package's, like -I
  bool reflection = true;    // reflect the program (needed for ProgramResult::reflection)
  bool spirv = false;        // or-ed with the manifest's spirv key; targets >= 330
  bool mesa = false;         // also validate with Mesa (a child process, started once)
};

enum class Stage { Vertex, Fragment };

struct StageSource {
  Stage stage = Stage::Vertex;
  std::string text;           // what `shadekit build` writes as <program>.<vert|frag>
  std::string line_map_json;  // its <program>.<stage>.map.json
  std::vector<std::uint32_t> spirv;  // with BuildOptions::spirv, on targets >= 330
};

// The parts of docs/reflection.md an engine binds by hand; Reflection::json has all of it.
struct Reflection {
  struct Variable {
    std::string name, type;
    int array_size = 1;
    int location = -1;  // -1: not given in the source
  };
  struct BlockMember {
    std::string name, type;  // as GL names it: "sk_LightSource[1].diffuse"
    int offset = 0, array_size = 1, array_stride = 0, matrix_stride = 0;
  };
  struct Block {
    std::string name;
    int binding = 0;
    int size = 0, buffer_size = 0;  // buffer_size: what to allocate (std140 padding)
    std::vector<BlockMember> members;
  };
  struct Selector {
    std::string uniform;
    std::vector<std::pair<std::string, int>> values;
  };
  std::string json;  // <target>/<program>.reflect.json, byte for byte
  std::vector<Variable> attributes, outputs, uniforms, samplers;
  std::vector<Block> blocks;
  std::vector<Selector> selectors;
};

struct ProgramResult {
  std::string program, target;
  bool ok = false;                   // no errors: stages hold the sources
  std::vector<StageSource> stages;   // vertex, fragment; empty when !ok
  std::optional<Reflection> reflection;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> dependencies;  // every file read (absolute paths or in-memory names)
};

// One program of a package given without a manifest.
struct ProgramSource {
  std::string name;
  std::string vertex, fragment;  // file names: keys of Sources::files, or disk paths
  Defines defines;
  std::vector<std::string> targets;  // empty: the package's
};

// A package without a manifest. With `files` empty every name is a disk path (relative ones
// from `root`); otherwise every name is a key of `files` and nothing is read from disk.
struct Sources {
  std::map<std::string, std::string> files;  // in-memory name ("shadekit/common.glsl") -> text
  std::vector<std::string> include_dirs;     // searched after the including file's folder
  std::vector<ProgramSource> programs;
  Defines defines;
  std::vector<std::string> targets;  // empty: 120 330 450 100es 300es, as a manifest's
  std::string root;                  // disk only; empty: the working folder
};

class SHADEKIT_EXPORT Package {
 public:
  // Loading never throws: a broken manifest or source gives !ok() and diagnostics().
  static Package from_manifest(const std::string& manifest_path);
  static Package from_sources(const Sources& sources);

  Package(Package&&) noexcept;
  Package& operator=(Package&&) noexcept;
  ~Package();

  bool ok() const;
  const std::vector<Diagnostic>& diagnostics() const;  // from loading
  bool in_memory() const;

  std::vector<std::string> programs() const;                             // in manifest order
  std::vector<std::string> targets(const std::string& program) const;  // its targets

  // Resolves, generates and validates one program for one target (glslang; Mesa too with
  // options.mesa), then strips and reflects as asked: the steps of `shadekit build`.
  ProgramResult build(const std::string& program, const std::string& target,
                      const BuildOptions& options = {});

  // Several builds, results in the order given. With options.mesa off they run on up to
  // `threads` threads at once (0: one per core; after the first build of each target glslang
  // shares its tables, so they scale); with Mesa they run one after the other (one child).
  std::vector<ProgramResult> build_all(const std::vector<std::pair<std::string, std::string>>& program_targets,
                                       const BuildOptions& options = {}, int threads = 0);

  // Every file the program reads for these targets (empty: all of its targets); resolution
  // only, no validation.
  std::vector<std::string> dependencies(const std::string& program, const BuildOptions& options = {},
                                        const std::vector<std::string>& targets = {});

  // Replaces (or adds) one in-memory file; later builds see the new text. False for a disk
  // package.
  bool set_file(const std::string& name, const std::string& text);

 private:
  struct Impl;
  explicit Package(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadekit
