// webgl_check: the page side and the report side of the browser test (run_webgl_check.sh
// drives Chromium between the two).
//
//   webgl_check page OUT_DIR PAGE.html
//       Writes a self-contained page that compiles and links every OUT_DIR/100es program in
//       WebGL 1 and every OUT_DIR/300es program in WebGL 2. The sources are embedded as JS
//       string literals; the page fetches nothing. It writes its results as JSON into
//       <pre id="result">, which `chromium --dump-dom` prints.
//   webgl_check report OUT_DIR DOM.html [--log BROWSER_LOG] [--root DIR]
//       Reads the dumped DOM (and Chromium's stderr log, for console messages that the
//       browser itself emits), prints one line per program and target with the info logs'
//       `S:LINE` locations mapped through the line maps to `module/file.glsl:LINE` (relative
//       to DIR when under it), then `N passed, N failed`. Exit status 0 when everything
//       passed, 1 otherwise.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The WebGL version that compiles each GLSL ES target folder.
struct TargetInfo {
  const char* dir;
  int webgl;
};
constexpr TargetInfo kTargets[] = {{"100es", 1}, {"300es", 2}};

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A JSON text made safe to sit inside a <script> element: '<', '>' and '&' only occur inside
// string literals in a JSON dump, where \u escapes mean the same characters. dump() with
// ensure_ascii escapes everything outside ASCII (U+2028/2029 included).
std::string script_safe_json(const json& j) {
  std::string s = j.dump(-1, ' ', true, json::error_handler_t::replace);
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    if (c == '<') o += "\\u003c";
    else if (c == '>') o += "\\u003e";
    else if (c == '&') o += "\\u0026";
    else o += c;
  }
  return o;
}

struct Program {
  std::string name;
  fs::path vert, frag;
};

std::vector<Program> programs_in(const fs::path& dir) {
  std::vector<Program> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".vert") continue;
    Program p{e.path().stem().string(), e.path(), e.path()};
    p.frag.replace_extension(".frag");
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const Program& a, const Program& b) { return a.name < b.name; });
  return out;
}

// The page's script. It runs synchronously while the page loads (compile and link status
// queries block), so the DOM that --dump-dom prints already holds the results.
constexpr const char* kScript = R"JS(
"use strict";
const consoleErrors = [];
window.addEventListener("error", (e) => consoleErrors.push("uncaught: " + e.message));
window.addEventListener("unhandledrejection", (e) => consoleErrors.push("unhandled rejection: " + e.reason));
// Recorded here, not passed on: messages in the browser's own log then all come from the browser.
for (const level of ["error", "warn"])
  console[level] = (...args) => consoleErrors.push("console." + level + ": " + args.join(" "));
function glErrors(gl) {
  const out = [];
  for (let e = gl.getError(), n = 0; e !== gl.NO_ERROR && n < 8; e = gl.getError(), ++n)
    out.push("GL error 0x" + e.toString(16));
  return out;
}
function runTarget(target) {
  const res = { target: target.dir, webgl: target.webgl, context: null, programs: [] };
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 4;
  const gl = canvas.getContext(target.webgl === 1 ? "webgl" : "webgl2");
  if (!gl) { res.error = "no WebGL " + target.webgl + " context"; return res; }
  canvas.addEventListener("webglcontextlost", () => consoleErrors.push("WebGL " + target.webgl + " context lost"));
  const dbg = gl.getExtension("WEBGL_debug_renderer_info");
  res.context = {
    version: gl.getParameter(gl.VERSION),
    glsl: gl.getParameter(gl.SHADING_LANGUAGE_VERSION),
    renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
  };
  const stages = [["vertex", gl.VERTEX_SHADER], ["fragment", gl.FRAGMENT_SHADER]];
  for (const p of target.programs) {
    const r = { name: p.name, ok: true, stages: {}, link: null, glErrors: [] };
    const prog = gl.createProgram();
    const shaders = [];
    for (const [stage, type] of stages) {
      const sh = gl.createShader(type);
      gl.shaderSource(sh, p[stage]);
      gl.compileShader(sh);
      const ok = !!gl.getShaderParameter(sh, gl.COMPILE_STATUS);
      r.stages[stage] = { ok: ok, log: gl.getShaderInfoLog(sh) || "" };
      if (!ok) r.ok = false;
      gl.attachShader(prog, sh);
      shaders.push(sh);
    }
    if (r.ok) {
      gl.linkProgram(prog);
      const ok = !!gl.getProgramParameter(prog, gl.LINK_STATUS);
      r.link = { ok: ok, log: gl.getProgramInfoLog(prog) || "" };
      if (!ok) r.ok = false;
    }
    for (const sh of shaders) { gl.detachShader(prog, sh); gl.deleteShader(sh); }
    gl.deleteProgram(prog);
    r.glErrors = glErrors(gl);
    if (r.glErrors.length) r.ok = false;
    res.programs.push(r);
  }
  const lose = gl.getExtension("WEBGL_lose_context");
  if (lose) lose.loseContext();
  return res;
}
const results = { complete: false, targets: [], consoleErrors: consoleErrors };
try {
  for (const t of TARGETS) results.targets.push(runTarget(t));
  results.complete = true;
} catch (e) {
  consoleErrors.push("exception: " + e + (e.stack ? " " + e.stack : ""));
}
// Only ASCII without '<', '>' and '&' in the text node: the DOM dump prints it verbatim.
document.getElementById("result").textContent = JSON.stringify(results).replace(
    /[<>&\u007f-\uffff]/g, (c) => "\\u" + c.charCodeAt(0).toString(16).padStart(4, "0"));
)JS";

int cmd_page(const fs::path& out_dir, const fs::path& page) {
  json targets = json::array();
  int count = 0;
  for (const auto& t : kTargets) {
    json progs = json::array();
    for (const auto& p : programs_in(out_dir / t.dir)) {
      auto v = read_text(p.vert);
      auto f = read_text(p.frag);
      if (!v || !f) {
        std::cerr << "webgl_check: cannot read " << (v ? p.frag : p.vert).string() << "\n";
        return 2;
      }
      progs.push_back({{"name", p.name}, {"vertex", *v}, {"fragment", *f}});
      ++count;
    }
    targets.push_back({{"dir", t.dir}, {"webgl", t.webgl}, {"programs", std::move(progs)}});
  }
  if (count == 0) {
    std::cerr << "webgl_check: no programs in " << (out_dir / "100es").string() << " or "
              << (out_dir / "300es").string() << "\n";
    return 2;
  }
  std::ofstream out(page, std::ios::binary);
  out << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>shadekit WebGL check</title>"
      << "</head>\n<body>\n<pre id=\"result\"></pre>\n<script>\nconst TARGETS = "
      << script_safe_json(targets) << ";\n"
      << kScript << "</script>\n</body></html>\n";
  if (!out) {
    std::cerr << "webgl_check: cannot write " << page.string() << "\n";
    return 2;
  }
  return 0;
}

// One stage's line map plus the #line directives of its text: an info log location S:N
// (source string S, line N, as the directives set them) becomes an output line, and the map
// turns that into the module file and line.
// A source path as the report shows it: relative to root when it lies under root.
std::string shown_path(const std::string& p, const fs::path& root) {
  if (root.empty() || p.empty() || p[0] != '/') return p;
  fs::path rel = fs::path(p).lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return p;
  return rel.string();
}

class StageLines {
 public:
  bool load(const fs::path& text_path, const fs::path& map_path, std::string* err) {
    auto text = read_text(text_path);
    auto map_text = read_text(map_path);
    if (!text || !map_text) {
      *err = "cannot read " + (text ? map_path : text_path).string();
      return false;
    }
    try {
      json m = json::parse(*map_text);
      files_ = m.at("files").get<std::vector<std::string>>();
      for (const auto& s : m.at("segments"))
        segments_.push_back({s.at(0).get<int>(), s.at(1).get<int>(), s.at(2).get<int>(), s.at(3).get<int>()});
    } catch (const std::exception& e) {
      *err = map_path.string() + ": " + e.what();
      return false;
    }
    // GLSL ES: after "#line N [S]" the next line is line N of source string S.
    static const std::regex line_re(R"(^\s*#\s*line\s+(\d+)(?:\s+(\d+))?\s*$)");
    std::istringstream in(*text);
    std::string l;
    int out_line = 0, str = 0, cur = 0;
    while (std::getline(in, l)) {
      ++out_line;
      ++cur;
      located_[{str, cur}] = out_line;
      std::smatch m;
      if (std::regex_match(l, m, line_re)) {
        cur = std::stoi(m[1]) - 1;
        if (m[2].matched) str = std::stoi(m[2]);
      }
    }
    return true;
  }
  // "module/file.glsl:LINE" for S:N, or nothing when the text has no such line.
  std::optional<std::string> resolve(int str, int line, const fs::path& root) const {
    auto it = located_.find({str, line});
    if (it == located_.end()) return std::nullopt;
    int out = it->second;
    for (const auto& s : segments_) {
      if (out >= s.out_first && out < s.out_first + s.count && s.file >= 0 &&
          s.file < static_cast<int>(files_.size()))
        return shown_path(files_[static_cast<std::size_t>(s.file)], root) + ":" +
               std::to_string(s.line_first + out - s.out_first);
    }
    return "output line " + std::to_string(out);
  }

 private:
  struct Segment {
    int out_first, file, line_first, count;
  };
  std::vector<std::string> files_;
  std::vector<Segment> segments_;
  std::map<std::pair<int, int>, int> located_;
};

// Each "S:LINE" that follows "ERROR: " / "WARNING: " (ANGLE's form) in an info log, mapped.
std::string map_log(const std::string& log, const StageLines* lines, const fs::path& root) {
  static const std::regex loc_re(R"((ERROR|WARNING|INFO): (\d+):(\d+):)");
  std::string out;
  auto begin = log.cbegin();
  std::smatch m;
  while (std::regex_search(begin, log.cend(), m, loc_re)) {
    out.append(begin, m[0].first);
    std::optional<std::string> where;
    if (lines) where = lines->resolve(std::stoi(m[2]), std::stoi(m[3]), root);
    out += m[1].str() + ": " + (where ? *where : m[2].str() + ":" + m[3].str() + " (not in the line map)") + ":";
    begin = m[0].second;
  }
  out.append(begin, log.cend());
  return out;
}

void print_log(const std::string& what, const std::string& log) {
  std::istringstream in(log);
  std::string l;
  bool any = false;
  while (std::getline(in, l)) {
    while (!l.empty() && (l.back() == '\r' || l.back() == '\0' || l.back() == ' ')) l.pop_back();
    if (l.empty()) continue;
    std::cout << "    " << what << ": " << l << "\n";
    any = true;
  }
  if (!any) std::cout << "    " << what << ": (empty info log)\n";
}

std::string unescape_entities(std::string s) {
  const std::pair<const char*, const char*> ents[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&nbsp;", " "}, {"&amp;", "&"}};
  for (const auto& [from, to] : ents)
    for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += std::string(to).size())
      s.replace(p, std::string(from).size(), to);
  return s;
}

// Every console message in Chromium's own log (--enable-logging=stderr), e.g. the WebGL
// implementation's "WebGL: INVALID_OPERATION: ..." or an uncaught exception. Chromium logs them
// all at INFO ("[pid:tid:time:INFO:CONSOLE:7] "text", source: URL (7)"; older versions
// "CONSOLE(7)"), whatever their console level; the page writes none itself, so each one counts.
std::vector<std::string> browser_console_errors(const fs::path& log_path) {
  std::vector<std::string> out;
  auto text = read_text(log_path);
  if (!text) return out;
  static const std::regex console_re(R"(:[A-Z0-9]+:CONSOLE[(:][^\]]*\] (.*))");
  std::istringstream in(*text);
  std::string l;
  while (std::getline(in, l)) {
    std::smatch m;
    if (std::regex_search(l, m, console_re)) out.push_back(m[1].str());
  }
  return out;
}

int cmd_report(const fs::path& out_dir, const fs::path& dom_path, const std::optional<fs::path>& log_path,
               const fs::path& root) {
  auto dom = read_text(dom_path);
  if (!dom) {
    std::cout << "FAIL: no DOM dump at " << dom_path.string() << "\n0 passed, 1 failed\n";
    return 1;
  }
  const std::string open = "<pre id=\"result\">";
  auto a = dom->find(open);
  auto b = a == std::string::npos ? a : dom->find("</pre>", a);
  json res;
  if (b != std::string::npos) {
    try {
      res = json::parse(unescape_entities(dom->substr(a + open.size(), b - a - open.size())));
    } catch (const std::exception&) {
      res = json();
    }
  }
  if (!res.is_object()) {
    std::cout << "FAIL: the page wrote no results (its script did not run or did not finish)\n"
              << "0 passed, 1 failed\n";
    return 1;
  }

  int passed = 0, failed = 0;
  for (const auto& t : res.value("targets", json::array())) {
    const std::string target = t.value("target", "?");
    const int webgl = t.value("webgl", 0);
    if (t.contains("error") || !t["context"].is_object()) {
      std::cout << "FAIL " << target << ": " << t.value("error", std::string("no context")) << "\n";
      ++failed;
      continue;
    }
    const json& c = t["context"];
    const std::string version = c.value("version", "");
    // The context must really be the WebGL version asked for.
    const std::string want = "WebGL " + std::to_string(webgl) + ".0";
    if (version.rfind(want, 0) != 0) {
      std::cout << "FAIL " << target << ": asked for WebGL " << webgl << ", got \"" << version << "\"\n";
      ++failed;
      continue;
    }
    std::cout << "# " << target << ": " << version << ", " << c.value("glsl", "") << ", renderer \""
              << c.value("renderer", "") << "\"\n";
    for (const auto& p : t.value("programs", json::array())) {
      const std::string name = p.value("name", "?");
      const std::string label = target + "/" + name + " (WebGL " + std::to_string(webgl) + ")";
      if (p.value("ok", false)) {
        std::cout << "PASS " << label << "\n";
        ++passed;
        continue;
      }
      ++failed;
      std::vector<std::string> what;
      for (const char* stage : {"vertex", "fragment"})
        if (p.contains("stages") && p["stages"].contains(stage) && !p["stages"][stage].value("ok", false))
          what.push_back(std::string(stage) + " compile");
      if (p["link"].is_object() && !p["link"].value("ok", false)) what.push_back("link");
      if (!p.value("glErrors", json::array()).empty()) what.push_back("GL errors");
      std::string whats;
      for (const auto& w : what) whats += (whats.empty() ? "" : ", ") + w;
      std::cout << "FAIL " << label << ": " << whats << " failed\n";
      for (const char* stage : {"vertex", "fragment"}) {
        if (!p.contains("stages") || !p["stages"].contains(stage)) continue;
        const json& s = p["stages"][stage];
        if (s.value("ok", false)) continue;
        const std::string ext = std::string(stage) == "vertex" ? ".vert" : ".frag";
        const fs::path text = out_dir / target / (name + ext);
        StageLines lines;
        std::string err;
        const bool have = lines.load(text, fs::path(text.string() + ".map.json"), &err);
        if (!have) std::cout << "    (no line map: " << err << ")\n";
        print_log(std::string(stage), map_log(s.value("log", ""), have ? &lines : nullptr, root));
      }
      if (p["link"].is_object() && !p["link"].value("ok", false)) print_log("link", p["link"].value("log", ""));
      for (const auto& e : p.value("glErrors", json::array())) std::cout << "    " << e.get<std::string>() << "\n";
    }
  }
  std::vector<std::string> console;
  for (const auto& e : res.value("consoleErrors", json::array())) console.push_back(e.get<std::string>());
  if (log_path)
    for (auto& e : browser_console_errors(*log_path)) console.push_back("browser: " + e);
  if (!console.empty()) {
    std::cout << "FAIL console: " << console.size() << " error(s)\n";
    for (const auto& e : console) std::cout << "    " << e << "\n";
    ++failed;
  }
  if (!res.value("complete", false)) {
    std::cout << "FAIL: the page did not finish\n";
    ++failed;
  }
  if (passed + failed == 0) {
    std::cout << "FAIL: no programs checked\n";
    ++failed;
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "page" && argc == 4) return cmd_page(argv[2], argv[3]);
  if (cmd == "report" && argc >= 4) {
    std::optional<fs::path> log;
    fs::path root;
    bool ok = true;
    for (int i = 4; i < argc; i += 2) {
      const std::string opt = argv[i];
      if (i + 1 >= argc) ok = false;
      else if (opt == "--log") log = argv[i + 1];
      else if (opt == "--root") root = fs::absolute(argv[i + 1]).lexically_normal();
      else ok = false;
    }
    if (ok) return cmd_report(argv[2], argv[3], log, root);
  }
  std::cerr << "usage: webgl_check page OUT_DIR PAGE.html\n"
               "       webgl_check report OUT_DIR DOM.html [--log BROWSER_LOG] [--root DIR]\n";
  return 2;
}
