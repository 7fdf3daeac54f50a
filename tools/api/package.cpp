// shadekit::Package: the run-time API over the toolchain's stages. A build is the same
// sequence `shadekit build` runs for one program and target (generate_variant per stage,
// validate_program, finish_program), so the sources are the ones it writes.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <cctype>
#include <exception>
#include <set>
#include <thread>

#include "api/convert.h"
#include "build/package_build.h"
#include "build/program_outputs.h"
#include "common/source_file.h"
#include "manifest/manifest.h"
#include "resolve/resolver.h"
#include "shadekit/shadekit.h"
#include "validate/mesa_check.h"

namespace shadekit {
namespace fs = std::filesystem;

namespace {

// In-memory files live under this absolute folder, which no real file is expected to use;
// messages and dependency lists name them without it.
const fs::path kMemoryRoot = "/<shadekit memory>";

bool any_error(const std::vector<Diagnostic>& ds) {
  return std::any_of(ds.begin(), ds.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

// In-memory names are kept normalized ("a/./b.glsl" and "a/b.glsl" are one file).
std::string normal_name(const std::string& name) { return fs::path(name).lexically_normal().generic_string(); }

// glslang names the offending token but often gives no column ("0:2: 'broken_name' :
// undeclared identifier"): the token's first whole occurrence on the reported line gives it,
// so a message points at file:line:col. (Only the API does this today; the place for it is
// validate/compiler_log.cpp, for the command's messages too.)
void add_columns(std::vector<sk::Diagnostic>* ds, const std::vector<fs::path>& files, sk::SourceCache* cache) {
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (auto& d : *ds) {
    if (d.line <= 0 || d.column > 0) continue;
    std::size_t q = d.message.find('\'');
    std::size_t e = q == std::string::npos ? q : d.message.find('\'', q + 1);
    if (e == std::string::npos || e == q + 1) continue;
    const std::string token = d.message.substr(q + 1, e - q - 1);
    for (const auto& path : files) {
      sk::Diagnostic err;
      const sk::SourceFile* f = cache->get(path, &err);
      if (!f || f->display != d.file) continue;
      std::size_t start = 0;
      for (int l = 1; l < d.line && start != std::string::npos; ++l) {
        start = f->text.find('\n', start);
        if (start != std::string::npos) ++start;
      }
      if (start == std::string::npos) break;
      const std::string line = f->text.substr(start, f->text.find('\n', start) - start);
      for (std::size_t at = line.find(token); at != std::string::npos; at = line.find(token, at + 1)) {
        bool whole = !ident(token.front()) || ((at == 0 || !ident(line[at - 1])) &&
                                               (at + token.size() >= line.size() || !ident(line[at + token.size()])));
        if (whole) {
          d.column = static_cast<int>(at) + 1;
          break;
        }
      }
      break;
    }
  }
}

}  // namespace

// Hidden: the library exports the API, not its inside (the class around it is exported).
struct __attribute__((visibility("hidden"))) Package::Impl {
  sk::Manifest manifest;
  bool memory = false;
  std::map<std::string, std::string> files;  // in-memory name -> text
  std::vector<Diagnostic> diags;
  std::unique_ptr<sk::MesaValidator> mesa;  // started at the first build that asks for Mesa

  std::string prefix() const { return memory ? kMemoryRoot.generic_string() + "/" : std::string(); }

  void error(std::string file, std::string msg) {
    diags.push_back({std::move(file), 0, 0, Severity::Error, std::move(msg), "api"});
  }

  // A fresh cache per build, so every build sees the files as they are now; in-memory files
  // are put in it before the resolver looks.
  void fill(sk::SourceCache* cache) {
    for (const auto& [name, text] : files) {
      sk::SourceFile f;
      f.path = (kMemoryRoot / name).lexically_normal();
      f.display = name;
      f.text = text;
      sk::Diagnostic d;
      if (sk::check_source_text(f.text, f.display, &d)) cache->add(std::move(f));
    }
  }

  std::string name_of(const fs::path& p) const {
    if (memory) {
      fs::path rel = p.lexically_relative(kMemoryRoot);
      if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
    }
    return p.generic_string();
  }

  const sk::ProgramSpec* program(const std::string& name) const {
    for (const auto& p : manifest.programs)
      if (p.name == name) return &p;
    return nullptr;
  }

  sk::Defines defines_of(const sk::ProgramSpec& p, const BuildOptions& o) const {
    sk::Defines defs = manifest.defines;
    defs.insert(defs.end(), p.defines.begin(), p.defines.end());
    defs.insert(defs.end(), o.defines.begin(), o.defines.end());
    return defs;
  }

  std::vector<fs::path> include_dirs(const BuildOptions& o) const {
    std::vector<fs::path> inc = manifest.include_dirs;
    for (const auto& d : o.include_dirs) inc.push_back(memory ? (kMemoryRoot / d).lexically_normal() : fs::absolute(d));
    return inc;
  }

  sk::VariantRequest request(const sk::ProgramSpec& p, const sk::Target& t, int stage, const BuildOptions& o,
                             bool uniform_blocks, sk::SourceCache* cache) const {
    sk::VariantRequest rq;
    rq.stage = stage == 0 ? sk::Stage::Vertex : sk::Stage::Fragment;
    rq.source = stage == 0 ? p.vertex : p.fragment;
    rq.target = t;
    rq.include_dirs = include_dirs(o);
    rq.defines = defines_of(p, o);
    rq.cache = cache;
    rq.uniform_blocks = uniform_blocks;
    return rq;
  }

  sk::OutputOptions outputs(const BuildOptions& o) const {
    sk::OutputOptions cli;
    cli.uniform_blocks = o.uniform_blocks;
    cli.strip = o.strip;
    sk::OutputOptions out = sk::merged_outputs(manifest.outputs, cli);
    // The API hands back sources and reflection; the header and Vulkan SPIR-V are files
    // only `shadekit build` writes.
    out.reflection = o.reflection;
    out.header = false;
    out.vulkan = false;
    return out;
  }

  void load_sources(const Sources& s);
  // shared: a cache already filled (build_all's, one for all its jobs), or null for one of its own.
  ProgramResult build(const std::string& program, const std::string& target, const BuildOptions& o,
                      sk::SourceCache* shared = nullptr);
};

void Package::Impl::load_sources(const Sources& s) {
  memory = !s.files.empty();
  for (const auto& [name, text] : s.files) files[normal_name(name)] = text;
  fs::path root = memory ? kMemoryRoot : s.root.empty() ? fs::current_path() : fs::absolute(s.root);
  manifest.root = root;
  manifest.path = root / "<sources>";
  manifest.display = memory ? "<memory>" : sk::display_path(root);
  manifest.name = "sources";
  auto file = [&](const std::string& name, const char* what) {
    fs::path p = (root / name).lexically_normal();
    std::error_code ec;
    if (memory ? !files.count(name_of(p)) : !fs::is_regular_file(p, ec))
      error(name, fmt::format("{} '{}' does not exist", what, name));
    return p;
  };
  auto targets = [&](const std::vector<std::string>& names) {
    std::vector<sk::Target> out;
    for (const auto& n : names) {
      auto t = sk::parse_target(n);
      if (t) out.push_back(*t);
      else error("", fmt::format("unknown target '{}'", n));
    }
    return out;
  };
  manifest.targets = targets(s.targets.empty() ? std::vector<std::string>{"120", "330", "450", "100es", "300es"}
                                               : s.targets);
  for (const auto& d : s.include_dirs) manifest.include_dirs.push_back((root / d).lexically_normal());
  manifest.defines = s.defines;
  std::set<std::string> names;
  for (const auto& p : s.programs) {
    if (p.name.empty() || !names.insert(p.name).second) error("", fmt::format("program name '{}' is empty or used twice", p.name));
    sk::ProgramSpec ps;
    ps.name = p.name;
    ps.vertex = file(p.vertex, "vertex source");
    ps.fragment = file(p.fragment, "fragment source");
    ps.defines = p.defines;
    ps.targets = targets(p.targets);
    manifest.programs.push_back(std::move(ps));
  }
  for (const auto& [name, text] : files) {
    std::string t = text;
    sk::Diagnostic d;
    if (!sk::check_source_text(t, name, &d)) diags.push_back(sk::api::to_public(d, ""));
  }
}

ProgramResult Package::Impl::build(const std::string& program, const std::string& target, const BuildOptions& o,
                                   sk::SourceCache* shared) {
  ProgramResult r;
  r.program = program;
  r.target = target;
  auto fail = [&](std::string msg) {
    r.diagnostics.push_back({"", 0, 0, Severity::Error, std::move(msg), "api"});
    return r;
  };
  if (any_error(diags)) return fail("the package did not load (see Package::diagnostics())");
  const sk::ProgramSpec* p = this->program(program);
  if (!p) return fail(fmt::format("no program '{}' in the package", program));
  auto t = sk::parse_target(target);
  if (!t) return fail(fmt::format("unknown target '{}'", target));
  if (o.mesa && !mesa) mesa = std::make_unique<sk::MesaValidator>();
  sk::MesaValidator* mv = o.mesa ? mesa.get() : nullptr;
  const bool spirv = o.spirv || manifest.spirv;
  const sk::OutputOptions out = outputs(o);

  sk::SourceCache own;
  if (!shared) fill(&own);
  sk::SourceCache& cache = shared ? *shared : own;
  sk::ProgramBuild pb;
  pb.program = program;
  pb.target = *t;
  std::vector<sk::Diagnostic> d;
  std::set<fs::path> seen;
  bool generated = true;
  for (int s = 0; s < 2; ++s) {
    pb.stages.push_back(sk::generate_variant(request(*p, *t, s, o, out.uniform_blocks, &cache)));
    const sk::Variant& v = pb.stages.back();
    d.insert(d.end(), v.diags.begin(), v.diags.end());
    generated = generated && !sk::has_errors(v.diags);
    for (const auto& dep : v.dependencies)
      if (seen.insert(dep).second) r.dependencies.push_back(name_of(dep));
  }
  if (generated) {
    sk::validate_program(pb, spirv, mv, &d);
    if (pb.glslang == sk::Check::Pass && pb.mesa != sk::Check::Fail)
      sk::finish_program(pb, out, defines_of(*p, o), spirv, mv, &d);
  }
  add_columns(&d, std::vector<fs::path>(seen.begin(), seen.end()), &cache);
  for (const auto& x : d) r.diagnostics.push_back(sk::api::to_public(x, prefix()));
  r.ok = generated && pb.glslang == sk::Check::Pass && pb.mesa != sk::Check::Fail && !sk::has_errors(d) &&
         (!o.reflection || pb.reflection);
  if (!r.ok) return r;
  for (std::size_t s = 0; s < pb.stages.size(); ++s) {
    const sk::Variant& v = pb.stages[s];
    StageSource ss;
    ss.stage = v.stage == sk::Stage::Vertex ? Stage::Vertex : Stage::Fragment;
    ss.text = v.text;
    ss.line_map_json = v.map.to_json(fmt::format("{}.{}", program, sk::stage_extension(v.stage)));
    if (s < pb.spirv.size()) ss.spirv = pb.spirv[s];
    r.stages.push_back(std::move(ss));
  }
  if (pb.reflection) r.reflection = sk::api::to_public(*pb.reflection);
  return r;
}

Package::Package(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Package::Package(Package&&) noexcept = default;
Package& Package::operator=(Package&&) noexcept = default;
Package::~Package() = default;

Package Package::from_manifest(const std::string& manifest_path) {
  auto impl = std::make_unique<Impl>();
  try {
    impl->manifest = sk::load_manifest(manifest_path);
  } catch (const sk::InputError& e) {
    impl->diags.push_back(sk::api::to_public(e.diag, ""));
  } catch (const std::exception& e) {
    impl->error(manifest_path, e.what());
  }
  return Package(std::move(impl));
}

Package Package::from_sources(const Sources& sources) {
  auto impl = std::make_unique<Impl>();
  impl->load_sources(sources);
  return Package(std::move(impl));
}

bool Package::ok() const { return !any_error(impl_->diags); }
const std::vector<Diagnostic>& Package::diagnostics() const { return impl_->diags; }
bool Package::in_memory() const { return impl_->memory; }

std::vector<std::string> Package::programs() const {
  std::vector<std::string> out;
  for (const auto& p : impl_->manifest.programs) out.push_back(p.name);
  return out;
}

std::vector<std::string> Package::targets(const std::string& program) const {
  std::vector<std::string> out;
  if (const sk::ProgramSpec* p = impl_->program(program))
    for (const auto& t : impl_->manifest.targets_of(*p)) out.push_back(t.name());
  return out;
}

namespace {

// A build's errors as its result: an input error at its file and line, anything else as text.
ProgramResult guarded(const std::string& program, const std::string& target, const std::string& prefix,
                      const std::function<ProgramResult()>& build) {
  try {
    return build();
  } catch (const sk::InputError& e) {
    ProgramResult r{program, target, false, {}, {}, {sk::api::to_public(e.diag, prefix)}, {}};
    return r;
  } catch (const std::exception& e) {
    ProgramResult r{program, target, false, {}, {}, {{"", 0, 0, Severity::Error, e.what(), "api"}}, {}};
    return r;
  }
}

}  // namespace

ProgramResult Package::build(const std::string& program, const std::string& target, const BuildOptions& options) {
  return guarded(program, target, impl_->prefix(), [&] { return impl_->build(program, target, options); });
}

std::vector<ProgramResult> Package::build_all(const std::vector<std::pair<std::string, std::string>>& jobs,
                                             const BuildOptions& options, int threads) {
  std::vector<ProgramResult> results(jobs.size());
  // Mesa validation goes through one child process: one build at a time then.
  int n = options.mesa ? 1 : threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n = std::min<int>(n, static_cast<int>(jobs.size()));
  // One cache for every job: each include is read (and checked) once per call, not once per
  // program and target (25 times for common.glsl in the bundled package).
  sk::SourceCache cache;
  impl_->fill(&cache);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < jobs.size();) {
      const auto& [program, target] = jobs[i];
      results[i] = guarded(program, target, impl_->prefix(), [&] { return impl_->build(program, target, options, &cache); });
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();  // the calling thread is one of the n
  for (auto& t : pool) t.join();
  return results;
}

std::vector<std::string> Package::dependencies(const std::string& program, const BuildOptions& options,
                                               const std::vector<std::string>& targets) {
  std::vector<std::string> out;
  const sk::ProgramSpec* p = impl_->program(program);
  if (!p || !ok()) return out;
  try {
    sk::SourceCache cache;
    impl_->fill(&cache);
    const bool blocks = impl_->outputs(options).uniform_blocks;
    std::set<fs::path> seen;
    std::vector<sk::Target> ts;
    for (const auto& name : targets)
      if (auto t = sk::parse_target(name)) ts.push_back(*t);
    if (targets.empty()) ts = impl_->manifest.targets_of(*p);
    for (const auto& t : ts)
      for (int s = 0; s < 2; ++s)
        for (const auto& dep : sk::generate_variant(impl_->request(*p, t, s, options, blocks, &cache)).dependencies)
          if (seen.insert(dep).second) out.push_back(impl_->name_of(dep));
  } catch (const std::exception&) {
  } catch (const sk::InputError&) {
  }
  return out;
}

bool Package::set_file(const std::string& name, const std::string& text) {
  if (!impl_->memory) return false;
  impl_->files[normal_name(name)] = text;
  return true;
}

std::string format_diagnostic(const Diagnostic& d) {
  sk::Diagnostic x{d.file, d.line, d.column,
                   d.severity == Severity::Error     ? sk::Severity::Error
                   : d.severity == Severity::Warning ? sk::Severity::Warning
                                                     : sk::Severity::Note,
                   d.message, d.origin};
  return sk::format_gcc(x);
}

}  // namespace shadekit
