// viewer_check: the test side of the web viewer page (shadekit build --web, docs/web-viewer.md),
// a checker for tests/browser/run_webgl_check.sh --checker ... --dir WEBDIR (docs/web-viewer.md, "Tests").
//
//   viewer_check plan WEBDIR REFDIR [--plant]
//       writes REFDIR/cases.json (the pictures the page is asked for) and prints, one case a
//       line, the `shadekit render` arguments of its reference picture REFDIR/NAME.png.
//       --plant: the cases of the planted-error test instead (no pictures).
//   viewer_check page WEBDIR PAGE.html              (SHADEKIT_VIEWER_CASES=REFDIR/cases.json)
//       the page of WEBDIR with its scripts inline, window.SHADEKIT_TEST set to the cases and,
//       for planted cases, the planted line swapped into the variants.
//   viewer_check report WEBDIR DOM.html --log BROWSER.log [--root R]
//       compares each case's read-back pixels with its reference PNG (tolerance below), or
//       checks that the planted error is reported at its module and line; any CONSOLE line of
//       the browser's log fails. Exit 0 all passed, 1 otherwise.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "render/png_writer.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

constexpr int kSize = 64;
// The comparison (docs/web-viewer.md, "Tolerance"). Silhouette pixels (within one pixel of
// the background in either picture) may differ by anything: SwiftShader and llvmpipe place
// edges at slightly different sub-pixel positions, so an edge pixel is the object in one and
// the background in the other. At most kEdgePixels of them. Every other channel must be within
// the case's tolerance: kTolerance 1/255 steps (both compute in 32-bit floats, with their own
// exp2/log2/pow and rounding), kLooseTolerance for the Cook-Torrance highlight on the torus,
// where the two differ by up to 8/255 (measured; the cause is not traced: see the docs).
constexpr int kTolerance = 3;
constexpr int kLooseTolerance = 10;
constexpr int kEdgePixels = kSize * kSize / 50;
// Inside pixels over the tolerance, allowed as long as there are this few: where the object
// hides itself (the torus's inner rim) and at the toon model's band boundaries (a step
// function: a value a rounding away from a threshold takes the other band).
constexpr int kInsideOutliers = 8;
// The planted error: this line of this module, in the uber-program's fragment stage.
constexpr const char* kPlantModule = "glsl/shadekit/blinn_phong.glsl";
constexpr const char* kPlantLine = "vec3 e = H - g.N;";
constexpr const char* kPlantWith = "vec3 e = H - sk_planted_undeclared;";
constexpr const char* kDiffuse[] = {"SK_DIFFUSE_LAMBERT", "SK_DIFFUSE_OREN_NAYAR", "SK_DIFFUSE_ASHIKHMIN_SHIRLEY",
                                    "SK_DIFFUSE_TOON"};
constexpr const char* kSpecular[] = {"SK_SPECULAR_NONE",  "SK_SPECULAR_PHONG", "SK_SPECULAR_BLINN_PHONG",
                                     "SK_SPECULAR_ASHIKHMIN_SHIRLEY", "SK_SPECULAR_WARD", "SK_SPECULAR_COOK_TORRANCE"};

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

json variants(const fs::path& web) {
  auto t = read_text(web / "variants.js");
  if (!t) throw std::runtime_error("cannot read " + (web / "variants.js").string());
  auto b = t->find('{'), e = t->rfind('}');
  return json::parse(t->substr(b, e - b + 1));
}

json make_case(const std::string& name, const std::string& program, int webgl) {
  return {{"name", name}, {"program", program}, {"webgl", webgl}, {"mesh", "sphere"}, {"diffuse", 0},
          {"specular", 2}, {"roughness", 0.3}, {"shininess", 32}, {"nu", 100}, {"nv", 100}, {"F0", -1},
          {"light", {0.5, 0.7, 1.0}}};
}

// `shadekit render` arguments for a case: the uniforms that frag declares only (render refuses
// a name the program lacks); a specialized case renders the uber-program with its two defines.
std::string render_args(const json& c, const std::string& frag, const fs::path& ref) {
  std::ostringstream a;
  auto num = [](const json& v) { return v.dump(); };
  a << "--program " << c["program"].get<std::string>() << " --target " << (c["webgl"] == 1 ? "100es" : "300es")
    << " --mesh " << c["mesh"].get<std::string>() << " --size " << kSize << "x" << kSize << " --samples 0"
    << " --shininess " << num(c["shininess"]) << " --light-position " << num(c["light"][0]) << ","
    << num(c["light"][1]) << "," << num(c["light"][2]) << ",0";
  if (c.value("specialized", false))
    a << " -D SK_DIFFUSE=" << kDiffuse[c["diffuse"].get<int>()] << " -D SK_SPECULAR=" << kSpecular[c["specular"].get<int>()];
  const std::pair<const char*, const char*> uniforms[] = {{"sk_diffuse_model", "diffuse"}, {"sk_specular_model", "specular"},
                                                          {"sk_roughness", "roughness"},   {"sk_F0", "F0"},
                                                          {"sk_nu", "nu"},                 {"sk_nv", "nv"}};
  for (const auto& [u, key] : uniforms)
    if (frag.find(std::string(" ") + u + ";") != std::string::npos) a << " --uniform " << u << "=" << num(c[key]);
  a << " -o " << (ref / (c["name"].get<std::string>() + ".png")).string();
  return a.str();
}

int plan(const fs::path& web, const fs::path& ref, bool plant, bool ui) {
  json v = variants(web), cases = json::array();
  if (ui) {  // the interactive page as it opens: no cases
    std::ofstream(ref / "cases.json") << json{{"size", kSize}, {"ui", true}, {"cases", cases}}.dump(1) << "\n";
    return 0;
  }
  std::vector<std::string> lines;
  for (int webgl : {1, 2}) {
    const std::string gl = "webgl" + std::to_string(webgl);
    if (plant) {
      json c = make_case("planted-" + gl, "uber", webgl);
      cases.push_back(c);
      continue;
    }
    for (const auto& [name, p] : v["programs"].items()) {
      const bool uber = p["specialized"].get<std::string>().empty();
      std::vector<json> list;
      if (!uber) {
        list.push_back(make_case(name + "-" + gl, name, webgl));
      } else {
        // Every diffuse model (with no specular term) and every specular one (over Lambert),
        // away from the defaults so that the sliders' uniforms matter; one torus.
        for (int d = 0; d < 4; ++d) {
          json c = make_case(name + "-d" + std::to_string(d) + "-s0-" + gl, name, webgl);
          c["diffuse"] = d;
          c["specular"] = 0;
          c["roughness"] = 0.6;
          list.push_back(c);
        }
        for (int s = 1; s < 6; ++s) {
          json c = make_case(name + "-d0-s" + std::to_string(s) + "-" + gl, name, webgl);
          c["specular"] = s;
          c["roughness"] = 0.35;
          c["shininess"] = 20;
          c["nu"] = 40;
          c["nv"] = 400;
          c["F0"] = s == 5 ? 0.3 : -1;
          c["light"] = {0.3, 0.6, 1.0};
          // The polar plot in and out of the plane of incidence: Ashikhmin-Shirley's lobe
          // (nu 40, nv 400) must differ between azimuth 0 and 90; Ward's (isotropic in the
          // uber-program: one roughness) must not depend on the azimuth.
          if (s == 3) c["lobes"] = {0, 90};
          if (s == 4) {
            c["lobes"] = {0, 45, 90};
            c["isotropic"] = true;
          }
          list.push_back(c);
          if (s == 3) {  // the isotropic control: nu = nv, the same plot at any azimuth
            json iso = c;
            iso["name"] = name + "-d0-s" + std::to_string(s) + "-isotropic-" + gl;
            iso["nu"] = iso["nv"] = 100;
            iso["lobes"] = {0, 45, 90};
            iso["isotropic"] = true;
            list.push_back(iso);
          }
        }
        // The torus (seen from 55 degrees above: grazing angles, the inner silhouette).
        const int torus_models[][2] = {{0, 0}, {0, 2}, {1, 0}, {0, 5}, {1, 5}};
        for (const auto& [d, s] : torus_models) {
          json t = make_case(name + "-torus-d" + std::to_string(d) + "-s" + std::to_string(s) + "-" + gl, name, webgl);
          t["mesh"] = "torus";
          t["diffuse"] = d;
          t["specular"] = s;
          if (s == 5) t["tolerance"] = kLooseTolerance;
          list.push_back(t);
        }
      }
      // The specialized twin of each uber case on the sphere (the page's toggle): its own
      // program, built with SK_DIFFUSE and SK_SPECULAR defined.
      if (uber) {
        const std::size_t n = list.size();
        for (std::size_t i = 0; i < n; ++i)
          if (list[i]["mesh"] == "sphere") {
            json c = list[i];
            c["name"] = c["name"].get<std::string>() + "-specialized";
            c["specialized"] = true;
            list.push_back(c);
          }
      }
      const std::string target = webgl == 1 ? "100es" : "300es";
      for (auto& c : list) {
        c["ref"] = (ref / (c["name"].get<std::string>() + ".png")).string();
        const std::string sname = name + "@" + c["diffuse"].dump() + "-" + c["specular"].dump();
        const json& stages = c.value("specialized", false) ? v["specializations"].at(sname) : p;
        lines.push_back(render_args(c, stages.at(target).at("frag").get<std::string>(), ref));
        cases.push_back(c);
      }
    }
  }
  json out = {{"size", kSize}, {"plant", plant}, {"cases", cases}};
  if (plant) {
    // The module line that the page must name: found in the module itself.
    auto root = std::getenv("SHADEKIT_SOURCE_DIR");
    fs::path module = fs::path(root ? root : ".") / kPlantModule;
    auto text = read_text(module);
    if (!text) throw std::runtime_error("cannot read " + module.string());
    std::istringstream in(*text);
    std::string l;
    int n = 0, at = 0;
    while (std::getline(in, l))
      if (++n && trim(l) == kPlantLine && !at) at = n;
    if (!at) throw std::runtime_error(module.string() + " has no line '" + kPlantLine + "'");
    out["expect"] = std::string("ERROR: ") + kPlantModule + ":" + std::to_string(at) + ":";
  }
  std::ofstream(ref / "cases.json") << out.dump(1) << "\n";
  for (const auto& l : lines) std::cout << l << "\n";
  return 0;
}

json load_cases() {
  const char* p = std::getenv("SHADEKIT_VIEWER_CASES");
  if (!p) throw std::runtime_error("SHADEKIT_VIEWER_CASES is not set");
  auto t = read_text(p);
  if (!t) throw std::runtime_error(std::string("cannot read ") + p);
  return json::parse(*t);
}

// JSON inside a <script>: "</" would end it.
std::string script_safe(std::string s) {
  for (std::size_t i = 0; (i = s.find("</", i)) != std::string::npos; i += 3) s.replace(i, 2, "<\\/");
  return s;
}

void replace_once(std::string& s, const std::string& what, const std::string& with) {
  auto i = s.find(what);
  if (i == std::string::npos) throw std::runtime_error("index.html has no '" + what + "'");
  s.replace(i, what.size(), with);
}

int page(const fs::path& web, const fs::path& out) {
  json cases = load_cases(), v = variants(web);
  auto html = read_text(web / "index.html");
  auto js = read_text(web / "viewer.js");
  if (!html || !js) throw std::runtime_error("cannot read " + web.string() + "/index.html or viewer.js");
  if (cases["plant"] == true) {
    int planted = 0;
    for (const char* t : {"100es", "300es"}) {
      std::string& frag = v["programs"]["uber"][t]["frag"].get_ref<std::string&>();
      auto i = frag.find(kPlantLine);
      if (i == std::string::npos) throw std::runtime_error(std::string("uber ") + t + " has no '" + kPlantLine + "'");
      frag.replace(i, std::strlen(kPlantLine), kPlantWith);
      ++planted;
    }
    std::cout << "# planted '" << kPlantWith << "' in uber (100es, 300es), expected: " << cases["expect"].get<std::string>()
              << "\n";
  }
  json test = {{"size", cases["size"]}, {"cases", cases["cases"]}};
  const std::string set_test = cases.value("ui", false) ? "" : "\nwindow.SHADEKIT_TEST = " + script_safe(test.dump()) + ";";
  replace_once(*html, "<script src=\"variants.js\"></script>",
               "<script>window.SHADEKIT_VARIANTS = " + script_safe(v.dump()) + ";" + set_test + "</script>");
  replace_once(*html, "<script src=\"viewer.js\"></script>", "<script>\n" + script_safe(*js) + "\n</script>");
  std::ofstream o(out, std::ios::binary);
  o << *html;
  return o ? 0 : 1;
}

std::string html_unescape(std::string s) {
  const std::pair<const char*, const char*> ents[] = {{"&quot;", "\""}, {"&#39;", "'"}, {"&lt;", "<"}, {"&gt;", ">"},
                                                      {"&amp;", "&"}};
  for (const auto& [e, c] : ents)
    for (std::size_t i = 0; (i = s.find(e, i)) != std::string::npos; i += std::strlen(c)) s.replace(i, std::strlen(e), c);
  return s;
}

std::vector<unsigned char> base64(const std::string& s) {
  std::vector<unsigned char> out;
  int val = 0, bits = -8;
  for (char ch : s) {
    const char* p = std::strchr("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/", ch);
    if (!p || ch == 0) continue;
    val = (val << 6) + static_cast<int>(p - "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/");
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<unsigned char>((val >> bits) & 0xff));
      bits -= 8;
    }
  }
  return out;
}

// The text of <pre id="ID"> in the dumped DOM (nullopt when the page has none).
std::optional<std::string> pre(const std::string& dom, const std::string& id) {
  const std::string open = "<pre id=\"" + id + "\">";
  auto b = dom.find(open), e = dom.find("</pre>", b);
  if (b == std::string::npos || e == std::string::npos) return std::nullopt;
  return html_unescape(dom.substr(b + open.size(), e - b - open.size()));
}

// Any console message in the browser's log fails (the page writes none itself).
int console_failures(const fs::path& log_path) {
  int failed = 0;
  if (auto log = read_text(log_path)) {
    std::istringstream in(*log);
    for (std::string l; std::getline(in, l);)
      if (l.find("CONSOLE") != std::string::npos) {
        ++failed;
        std::cout << "FAIL console: " << l << "\n";
      }
  }
  return failed;
}

// The polar plot's samples at the case's azimuths: an isotropic lobe the same at each (within
// two of the plot's 8/255 steps: the frame rotates, the rounding with it), an anisotropic one
// different between the first two by more than a fifth of its peak.
bool check_lobes(const json& c, const json& r, std::string* note) {
  const auto& want = c["lobes"];
  if (!r.contains("lobes") || r["lobes"].size() != want.size()) {
    *note = "the page gave no polar plot samples for azimuths " + want.dump();
    return false;
  }
  std::vector<std::vector<double>> l;
  for (const auto& x : r["lobes"]) l.push_back(x.get<std::vector<double>>());
  double peak = 0, diff = 0;
  for (const auto& v : l)
    for (double x : v) peak = std::max(peak, x);
  for (std::size_t k = 1; k < l.size(); ++k)
    for (std::size_t i = 0; i < l[0].size() && i < l[k].size(); ++i) diff = std::max(diff, std::abs(l[k][i] - l[0][i]));
  std::ostringstream m;
  m << "; polar plot at azimuths " << want.dump() << ": peak " << peak << ", largest difference " << diff;
  *note = m.str();
  if (peak <= 0) return *note += " (an empty plot)", false;
  if (c.value("isotropic", false)) return diff <= 2 * 8.0 / 255 + 1e-9 || (*note += " (isotropic: must not depend on the azimuth)", false);
  return diff > 0.2 * peak || (*note += " (anisotropic: must depend on the azimuth)", false);
}

int report(const fs::path& dom_path, const fs::path& log_path) {
  json cases = load_cases();
  auto dom = read_text(dom_path);
  if (!dom) throw std::runtime_error("cannot read " + dom_path.string());
  if (cases.value("ui", false)) {  // the interactive page opened: drawn in WebGL 2, no errors
    const std::string context = pre(*dom, "context").value_or(""), errors = pre(*dom, "errors").value_or("?");
    const bool ok = context.rfind("WebGL 2.0", 0) == 0 && errors.empty() && !pre(*dom, "values").value_or("").empty();
    std::cout << (ok ? "PASS" : "FAIL") << " interactive page: context '" << context << "', errors '" << errors << "'\n";
    const int failed = console_failures(log_path) + (ok ? 0 : 1);
    std::cout << (ok ? 1 : 0) << " passed, " << failed << " failed\n";
    return failed ? 1 : 0;
  }
  auto b = dom->find("<pre id=\"result\">"), e = dom->find("</pre>", b);
  if (b == std::string::npos || e == std::string::npos) {
    std::cout << "FAIL: the page wrote no result (its script did not run to the end)\n";
    return 1;
  }
  b += std::strlen("<pre id=\"result\">");
  const std::string text = html_unescape(dom->substr(b, e - b));
  if (text.empty()) {
    std::cout << "FAIL: the page wrote no result (its script did not run to the end)\n";
    return 1;
  }
  json res = json::parse(text);
  if (res.contains("error")) {
    std::cout << "FAIL: uncaught error in the page: " << res["error"].get<std::string>() << "\n";
    return 1;
  }
  int passed = 0, failed = 0;
  const int n = cases["size"].get<int>();
  for (const auto& c : cases["cases"]) {
    const std::string name = c["name"].get<std::string>();
    const json* r = nullptr;
    for (const auto& x : res["cases"])
      if (x["name"] == name) r = &x;
    std::string errors;
    if (r)
      for (const auto& x : (*r)["errors"]) errors += x.get<std::string>() + "\n";
    auto fail = [&](const std::string& why) {
      ++failed;
      std::cout << "FAIL " << name << ": " << why << "\n";
      std::istringstream in(errors);
      for (std::string l; std::getline(in, l);) std::cout << "    " << l << "\n";
    };
    if (!r) { fail("no result"); continue; }
    const std::string version = r->value("version", "?");
    if (c["webgl"] == 2 ? version.rfind("WebGL 2.0", 0) != 0 : version.rfind("WebGL 1.0", 0) != 0) {
      fail("context is '" + version + "'");
      continue;
    }
    if (cases["plant"] == true) {
      const std::string expect = cases["expect"].get<std::string>();
      if (errors.find(expect) == std::string::npos) { fail("the planted error is not reported at '" + expect + "'"); continue; }
      ++passed;
      std::istringstream in(errors);
      std::string first;
      for (std::string l; std::getline(in, l);)
        if (l.find(expect) != std::string::npos && first.empty()) first = trim(l);
      std::cout << "PASS " << name << " (" << version << "): " << first << "\n";
      continue;
    }
    if (!errors.empty()) { fail("compile, link or GL error"); continue; }
    std::string lobe_note;
    if (c.contains("lobes") && !check_lobes(c, *r, &lobe_note)) { fail(lobe_note); continue; }
    sk::Image ref_img;
    std::string png_error;
    if (!sk::read_png(c["ref"].get<std::string>(), &ref_img, &png_error) || ref_img.width != n || ref_img.height != n) {
      fail("cannot read the reference " + c["ref"].get<std::string>() + (png_error.empty() ? "" : ": " + png_error));
      continue;
    }
    // Back to the PNG's 8-bit values, top row first (read_png gives GL order, bottom first).
    std::vector<unsigned char> ref_rgb(static_cast<std::size_t>(n) * n * 3);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int k = 0; k < 3; ++k)
          ref_rgb[(static_cast<std::size_t>(y) * n + x) * 3 + k] = static_cast<unsigned char>(
              std::lround(255.0f * ref_img.rgba[(static_cast<std::size_t>(n - 1 - y) * n + x) * 4 + k]));
    const unsigned char* ref = ref_rgb.data();
    std::vector<unsigned char> px = base64(r->value("rgb", ""));
    if (px.size() != static_cast<std::size_t>(n * n * 3)) { fail("read-back has " + std::to_string(px.size()) + " bytes"); continue; }
    const int tol = c.value("tolerance", kTolerance);
    auto at = [&](const unsigned char* img, int y, int x, int k, bool flipped) {
      return static_cast<int>(img[static_cast<std::size_t>(((flipped ? n - 1 - y : y) * n + x) * 3 + k)]);
    };
    auto background = [&](const unsigned char* img, int y, int x, bool flipped) {
      return at(img, y, x, 0, flipped) == 26 && at(img, y, x, 1, flipped) == 26 && at(img, y, x, 2, flipped) == 31;
    };
    std::vector<int> inside;  // each inside pixel's largest channel difference
    int edge_pixels = 0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        bool edge = false;
        for (int yy = std::max(0, y - 1); yy <= std::min(n - 1, y + 1); ++yy)
          for (int xx = std::max(0, x - 1); xx <= std::min(n - 1, x + 1); ++xx)
            edge = edge || background(px.data(), yy, xx, true) != background(ref, yy, xx, false);
        int d = 0;
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(at(px.data(), y, x, k, true) - at(ref, y, x, k, false)));
        if (edge) {
          edge_pixels += d > tol;
          continue;
        }
        inside.push_back(d);
      }
    std::sort(inside.rbegin(), inside.rend());
    const int over = static_cast<int>(std::count_if(inside.begin(), inside.end(), [&](int d) { return d > tol; }));
    const int max_inner = inside.empty() ? 0 : inside.front();
    const int max_rest = static_cast<int>(inside.size()) > kInsideOutliers ? inside[kInsideOutliers] : 0;
    std::ostringstream m;
    m << "inside max " << max_inner << "/255, " << max_rest << "/255 without the " << kInsideOutliers
      << " largest (tolerance " << tol << "), " << over << " inside and " << edge_pixels
      << " silhouette pixels over it";
    if (over > kInsideOutliers || edge_pixels > kEdgePixels) {
      fail(m.str() + " (allowed: " + std::to_string(kInsideOutliers) + " inside, " + std::to_string(kEdgePixels) +
           " silhouette)");
      continue;
    }
    ++passed;
    std::cout << "PASS " << name << " (" << version << "): " << m.str() << lobe_note << "\n";
  }
  if (cases["plant"] == true && pre(*dom, "errors").value_or("").find(cases["expect"].get<std::string>()) == std::string::npos) {
    ++failed;
    std::cout << "FAIL the page's error panel does not show " << cases["expect"].get<std::string>() << "\n";
  }
  failed += console_failures(log_path);
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed || !passed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> a(argv + 1, argv + argc);
    if (a.size() >= 3 && a[0] == "plan")
      return plan(a[1], a[2], a.size() > 3 && a[3] == "--plant", a.size() > 3 && a[3] == "--ui");
    if (a.size() == 3 && a[0] == "page") return page(a[1], a[2]);
    if (a.size() >= 3 && a[0] == "report") {
      fs::path log;
      for (std::size_t i = 3; i + 1 < a.size(); ++i)
        if (a[i] == "--log") log = a[i + 1];
      return report(a[2], log);
    }
  } catch (const std::exception& e) {
    std::cerr << "viewer_check: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: viewer_check plan WEBDIR REFDIR [--plant] | page WEBDIR PAGE.html | report WEBDIR DOM.html "
               "--log LOG [--root R]\n";
  return 2;
}
