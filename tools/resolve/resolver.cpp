#include "resolve/resolver.h"

#include <algorithm>

#include <fmt/format.h>

#include <optional>

#include "resolve/macros.h"

namespace sk {
namespace fs = std::filesystem;

const SourceFile* SourceCache::get(const fs::path& absolute, Diagnostic* err) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = files_.find(absolute);
  if (it == files_.end()) {
    Diagnostic d;
    auto f = read_source(absolute, &d);
    std::unique_ptr<SourceFile> p = f ? std::make_unique<SourceFile>(std::move(*f)) : nullptr;
    it = files_.emplace(absolute, std::make_pair(std::move(p), d)).first;
  }
  if (!it->second.first) *err = it->second.second;
  return it->second.first.get();
}

void SourceCache::add(SourceFile file) {
  std::lock_guard<std::mutex> lock(mu_);
  fs::path p = file.path;
  files_[p] = {std::make_unique<SourceFile>(std::move(file)), Diagnostic{}};
}

bool SourceCache::contains(const fs::path& absolute) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = files_.find(absolute);
  return it != files_.end() && it->second.first;
}

namespace {

// Removes comments from one line, carrying /* */ state across lines, so a commented-out
// directive is never taken for a live one. Comment bytes become spaces (columns stay).
std::string strip_comments(const std::string& line, bool* in_block) {
  std::string out = line;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (*in_block) {
      if (out.compare(i, 2, "*/") == 0) { out[i] = out[i + 1] = ' '; ++i; *in_block = false; }
      else out[i] = ' ';
    } else if (out.compare(i, 2, "//") == 0) {
      out.resize(i);
      break;
    } else if (out.compare(i, 2, "/*") == 0) {
      out[i] = out[i + 1] = ' ';
      ++i;
      *in_block = true;
    }
  }
  return out;
}

struct Cond {
  bool parent_active;
  bool active;      // this group is being emitted
  bool taken;       // some branch of this #if was taken
  bool seen_else;
  int line;
  bool driver = false;  // decided by the compiler (a GL_ macro only it knows): every branch kept
};

// How a condition reads here: true, false, or the driver's to decide.
enum class Test { False, True, Driver };

class Resolver {
 public:
  Resolver(const ResolveOptions& o, ResolveResult* r) : opts_(o), r_(r) {
    cache_ = o.cache ? o.cache : &own_cache_;
    for (const auto& [k, v] : o.predefines) macros_.define(k, v);
  }

  void run(const fs::path& entry) {
    std::error_code ec;
    fs::path abs = fs::absolute(entry, ec).lexically_normal();
    Diagnostic err;
    const SourceFile* f = cache_->get(abs, &err);
    if (!f) { r_->diags.push_back(err); return; }
    run(*f);
  }

  void run(const SourceFile& f) {
    if (f.text.find_first_not_of(" \t\n") == std::string::npos)
      error(f.display, 0, 0, "file is empty: a program stage needs at least a main()");
    process(f);
    r_->macros = macros_.object_like();
  }

 private:
  void error(const std::string& file, int line, int col, std::string msg) {
    r_->diags.push_back({file, line, col, Severity::Error, std::move(msg), "resolve"});
  }

  int file_index(const SourceFile& f) {
    for (std::size_t i = 0; i < r_->paths.size(); ++i)
      if (r_->paths[i] == f.path) return static_cast<int>(i);
    r_->paths.push_back(f.path);
    r_->files.push_back(f.display);
    return static_cast<int>(r_->files.size()) - 1;
  }

  std::optional<fs::path> search(const std::string& name, const fs::path& from_dir) {
    std::error_code ec;
    std::vector<fs::path> dirs{from_dir};
    dirs.insert(dirs.end(), opts_.include_dirs.begin(), opts_.include_dirs.end());
    for (const auto& d : dirs) {
      fs::path p = fs::absolute(d / name, ec).lexically_normal();
      if (cache_->contains(p) || fs::is_regular_file(p, ec)) return p;
    }
    return std::nullopt;
  }

  // Parses the operand of #include; returns the path or reports an error.
  std::optional<std::string> include_name(std::string_view rest, const SourceFile& f, int line,
                                          int col) {
    if (rest.empty()) { error(f.display, line, col, "#include needs a \"path\""); return {}; }
    if (rest.front() == '<') {
      error(f.display, line, col,
            "angle-bracket includes are not supported: write #include \"path\" (searched "
            "beside this file, then in the include folders)");
      return {};
    }
    if (rest.front() != '"') { error(f.display, line, col, "#include expects \"path\""); return {}; }
    std::size_t close = rest.find('"', 1);
    if (close == std::string_view::npos) {
      error(f.display, line, col + static_cast<int>(rest.size()),
            "missing closing '\"' in #include");
      return {};
    }
    std::string name(rest.substr(1, close - 1));
    if (name.empty()) { error(f.display, line, col, "#include \"\" names no file"); return {}; }
    if (rest.substr(close + 1).find_first_not_of(" \t") != std::string_view::npos) {
      error(f.display, line, col, "unexpected text after #include \"" + name + "\"");
      return {};
    }
    return name;
  }

  void process(const SourceFile& f) {
    int idx = file_index(f);
    stack_.push_back({f.path, f.display, 0});
    done_.push_back(f.path);
    std::vector<Cond> conds;
    bool in_block = false;
    std::size_t pos = 0;
    int line = 0;
    while (pos <= f.text.size()) {
      std::size_t nl = f.text.find('\n', pos);
      if (nl == std::string::npos) nl = f.text.size();
      if (pos == f.text.size() && nl == pos) break;  // no line after a final newline
      std::string text = f.text.substr(pos, nl - pos);
      pos = nl + 1;
      ++line;
      bool active = conds.empty() || conds.back().active;
      bool was_block = in_block;
      std::string code = strip_comments(text, &in_block);
      std::string_view name, rest;
      // Inactive text is left out of the output (a specialized program carries only what
      // it uses), except a line that opens or closes a block comment, which the compiler
      // still reads in a skipped group.
      bool droppable = !active && !was_block && !in_block;
      if (was_block || !split_directive(code, &name, &rest)) {
        if (!droppable) r_->lines.push_back({idx, line, text, false});
        continue;
      }
      int col = static_cast<int>(code.find('#')) + 1;
      int rest_col = rest.empty() ? col : static_cast<int>(rest.data() - code.data()) + 1;
      std::string emit = text;
      if (name == "if" || name == "ifdef" || name == "ifndef") {
        Test v = active ? test(name, rest, f, line, rest_col) : Test::False;
        if (v == Test::Driver) conds.push_back({active, active, false, false, line, true});
        else conds.push_back({active, active && v == Test::True, active && v == Test::True, false, line});
      } else if (name == "elif" || name == "else") {
        if (conds.empty() || conds.back().seen_else) {
          error(f.display, line, col, fmt::format("#{} without a matching #if", name));
        } else {
          Cond& c = conds.back();
          Test v = name == "else" || c.driver || !c.parent_active || c.taken ? Test::True
                                                                             : test("if", rest, f, line, rest_col);
          if (v == Test::Driver) c.driver = true;  // from here on the compiler chooses
          c.active = c.driver ? c.parent_active : c.parent_active && !c.taken && v == Test::True;
          c.taken = c.taken || (c.active && !c.driver);
          c.seen_else = name == "else";
        }
      } else if (name == "endif") {
        if (conds.empty()) error(f.display, line, col, "#endif without a matching #if");
        else conds.pop_back();
      } else if (!active) {
        if (droppable) continue;
        if (name == "include") emit = "// (inactive) " + text;
      } else if (name == "define") {
        define(rest);
      } else if (name == "undef") {
        macros_.undefine(std::string(rest));
      } else if (name == "version") {
        error(f.display, line, col,
              "#version in a source: sources are version-neutral, the generator writes "
              "#version for each target");
      } else if (name == "pragma" && rest == "once") {
        emit = "";  // every file is pasted at most once anyway
      } else if (name == "include") {
        stack_.back().line = line;
        auto inc = include_name(rest, f, line, rest_col);
        if (inc) include(*inc, f, line, rest_col);
        continue;  // the #include line itself is replaced by the file
      }
      bool hoist = active && conds.empty() && name == "extension";
      r_->lines.push_back({idx, line, emit, hoist});
    }
    if (!conds.empty())
      error(f.display, conds.back().line, 0, "#if without a matching #endif");
    stack_.pop_back();
  }

  // A GL_ name neither defined here nor known to be absent: only the compiler knows it.
  bool driver_macro(std::string_view n) const {
    return n.size() > 3 && n.substr(0, 3) == "GL_" && !macros_.defined(std::string(n)) &&
           std::find(opts_.absent_gl_macros.begin(), opts_.absent_gl_macros.end(), n) == opts_.absent_gl_macros.end();
  }

  Test test(std::string_view kind, std::string_view rest, const SourceFile& f, int line, int col) {
    if (kind == "ifdef" || kind == "ifndef") {
      std::string n(rest);
      if (n.empty()) { error(f.display, line, col, fmt::format("#{} needs a macro name", kind)); return Test::False; }
      if (driver_macro(n)) return Test::Driver;
      return macros_.defined(n) == (kind == "ifdef") ? Test::True : Test::False;
    }
    for (std::size_t i = 0; i < rest.size();) {  // any identifier of the driver's in the expression
      unsigned char c = static_cast<unsigned char>(rest[i]);
      if (!std::isalpha(c) && c != '_') {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[j])) || rest[j] == '_')) ++j;
      if (driver_macro(rest.substr(i, j - i))) return Test::Driver;
      i = j;
    }
    std::string err;
    auto v = macros_.evaluate(rest, &err);
    if (!v) { error(f.display, line, col, err); return Test::False; }
    return *v != 0 ? Test::True : Test::False;
  }

  void define(std::string_view rest) {
    std::size_t i = 0;
    while (i < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[i])) || rest[i] == '_')) ++i;
    std::string name(rest.substr(0, i));
    if (name.empty()) return;  // the compiler reports malformed #define
    bool fn = i < rest.size() && rest[i] == '(';
    std::string_view value = rest.substr(i);
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
    macros_.define(name, fn ? "" : std::string(value), fn);
  }

  void include(const std::string& name, const SourceFile& from, int line, int col) {
    auto found = search(name, from.path.parent_path());
    if (!found) {
      error(from.display, line, col,
            fmt::format("cannot find \"{}\" (searched beside this file{})", name,
                        opts_.include_dirs.empty() ? "" : " and in the include folders"));
      return;
    }
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i].path != *found) continue;
      std::string chain;
      for (std::size_t j = i; j < stack_.size(); ++j) chain += stack_[j].display + " -> ";
      chain += stack_[i].display;
      error(from.display, line, col, "include cycle: " + chain);
      return;
    }
    for (const auto& p : done_)
      if (p == *found) return;  // each file is pasted once per output
    Diagnostic err;
    const SourceFile* f = cache_->get(*found, &err);
    if (!f) {
      r_->diags.push_back(err);
      r_->diags.push_back({from.display, line, col, Severity::Note,
                           fmt::format("\"{}\" is included from here", name), "resolve"});
      return;
    }
    process(*f);
  }

  struct Frame {
    fs::path path;
    std::string display;
    int line;
  };
  const ResolveOptions& opts_;
  ResolveResult* r_;
  SourceCache own_cache_;
  SourceCache* cache_;
  MacroTable macros_;
  std::vector<Frame> stack_;
  std::vector<fs::path> done_;
};

}  // namespace

ResolveResult resolve_source(const SourceFile& entry, const ResolveOptions& opts) {
  ResolveResult r;
  Resolver(opts, &r).run(entry);
  return r;
}

ResolveResult resolve_file(const fs::path& entry, const ResolveOptions& opts) {
  ResolveResult r;
  Resolver(opts, &r).run(entry);
  return r;
}

}  // namespace sk
