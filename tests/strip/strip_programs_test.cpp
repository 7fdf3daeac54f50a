// Every program of manifest.toml at every target, stripped: both validators accept the
// stripped stages, the line map and the #line directives name the right module:line, and
// the size goals hold. The size table is printed by PrintsTheSizeTable.
#include <gtest/gtest.h>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "strip_support.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk::test {
namespace {

std::string where(const StrippedProgram& p, std::size_t s) {
  return p.program + " " + p.target.name() + " " + stage_name(p.full[s].stage);
}

std::vector<StageText> texts(const std::vector<Variant>& vs) {
  std::vector<StageText> st;
  for (const auto& v : vs) st.push_back({v.stage, &v.text_plain, &v.map, "stage"});
  return st;
}

TEST(stripPrograms, StripsEveryProgramAtEveryTarget) {
  const auto& all = stripped_programs();
  EXPECT_EQ(all.size(), 25u);  // 5 programs x 5 targets
  for (const auto& p : all)
    for (std::size_t s = 0; s < p.full.size(); ++s) {
      EXPECT_TRUE(p.full[s].ok()) << where(p, s);
      for (const auto& d : p.strip_diags[s]) ADD_FAILURE() << where(p, s) << ": " << format_gcc(d);
      EXPECT_LT(p.stripped[s].text.size(), p.full[s].text.size()) << where(p, s);
    }
}

TEST(stripPrograms, GlslangAcceptsTheStrippedProgramsWithTheSameActiveUniforms) {
  for (const auto& p : stripped_programs()) {
    GlslangOutcome g = glslang_validate(p.target, texts(p.stripped), false);
    EXPECT_TRUE(g.ok) << p.program << " " << p.target.name() << ": "
                      << (g.diags.empty() ? "" : format_gcc(g.diags.front()));
    EXPECT_EQ(glslang_active_uniforms(p.target, texts(p.stripped)), glslang_active_uniforms(p.target, texts(p.full)))
        << p.program << " " << p.target.name();
  }
}

TEST(stripPrograms, MesaAcceptsTheStrippedPrograms) {
  MesaValidator mesa;
  for (const auto& p : stripped_programs()) {
    MesaOutcome m = mesa.validate(p.target, texts(p.stripped));
    EXPECT_EQ(m.status, Check::Pass) << p.program << " " << p.target.name() << ": " << m.note << " "
                                     << (m.diags.empty() ? "" : format_gcc(m.diags.front()));
  }
}

TEST(stripPrograms, MeetsTheSizeGoals) {
  for (const auto& p : stripped_programs())
    for (std::size_t s = 0; s < p.full.size(); ++s) {
      const Variant& f = p.full[s];
      const Variant& x = p.stripped[s];
      if (p.program == "lambert" && f.stage == Stage::Fragment) {
        // Under 40 lines; ES 1.00 adds its two precision fallback groups (#ifdef
        // GL_FRAGMENT_PRECISION_HIGH, 8 lines), which only the driver can decide.
        const std::size_t bound = p.target.es && p.target.version == 100 ? 48 : 40;
        EXPECT_LT(lines_of(x.text).size(), bound) << where(p, s) << "\n" << x.text;
      }
      if (p.program.rfind("uber", 0) == 0) {
        EXPECT_LE(2 * x.text.size(), f.text.size()) << where(p, s);
      }
    }
}

TEST(stripPrograms, PrintsTheSizeTable) { std::cout << size_table(stripped_programs()); }

// Comments become one space, as the stripper writes them; block comments span lines.
std::vector<std::string> code_lines(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  bool block = false;
  for (const auto& l : lines) {
    std::string o;
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (block) {
        if (l.compare(i, 2, "*/") == 0) block = false, ++i, o += ' ';
      } else if (l.compare(i, 2, "//") == 0) {
        o += ' ';
        break;
      } else if (l.compare(i, 2, "/*") == 0) {
        block = true, ++i;
      } else {
        o += l[i];
      }
    }
    out.push_back(o);
  }
  return out;
}

std::string squeeze(const std::string& s) {
  std::string o;
  for (char c : s)
    if (c == ' ' || c == '\t') {
      if (!o.empty() && o.back() != ' ') o += ' ';
    } else {
      o += c;
    }
  while (!o.empty() && o.back() == ' ') o.pop_back();
  return o;
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

const std::vector<std::string>& source_lines(const std::string& file) {
  static std::map<std::string, std::vector<std::string>> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return cache[file] = code_lines(lines_of(ss.str()));
}

TEST(stripPrograms, EveryKeptLineMapsToTheLineItCameFrom) {
  for (const auto& p : stripped_programs())
    for (std::size_t s = 0; s < p.full.size(); ++s) {
      SCOPED_TRACE(where(p, s));
      const Variant& v = p.stripped[s];
      const Variant& f = p.full[s];
      // The full variant's generated text, each prelude line squeezed and all of it joined.
      std::string prelude;
      auto fl = lines_of(f.text);
      for (std::size_t i = 0; i < fl.size(); ++i)
        if (f.map.lookup(static_cast<int>(i) + 1)->file == f.map.files()[0] && !fl[i].starts_with("#line "))
          prelude += " " + squeeze(trim(code_lines({fl[i]})[0]));
      prelude += " ";
      auto lines = lines_of(v.text), plain = lines_of(v.text_plain);
      ASSERT_EQ(lines.size(), plain.size());
      ASSERT_EQ(static_cast<int>(lines.size()), v.map.output_lines());
      const int bias = v.target.line_directive_names_next_line() ? 0 : 1;
      int cur_file = -1, cur_line = 0;  // what the compiler numbers the line, after a #line
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        SourceLoc loc = *v.map.lookup(static_cast<int>(i) + 1);
        ++cur_line;
        if (l.starts_with("#line ")) {
          EXPECT_EQ(plain[i], "");
          EXPECT_EQ(loc.file, v.map.files()[0]);
          int n = 0, file = 0;
          ASSERT_EQ(std::sscanf(l.c_str(), "#line %d %d", &n, &file), 2) << l;
          cur_file = file;
          cur_line = n + bias - 1;
          continue;
        }
        EXPECT_EQ(plain[i], l);
        EXPECT_FALSE(l.empty());
        if (loc.file == v.map.files()[0]) {
          // Generated text: each of its declarations (or its directive) is the full prelude's.
          std::string item;
          int depth = 0;
          for (char c : squeeze(l) + " ") {
            item += c;
            depth += c == '{' ? 1 : c == '}' ? -1 : 0;
            if (c == ';' && depth == 0) {
              EXPECT_NE(prelude.find(" " + trim(item) + " "), std::string::npos) << "'" << trim(item) << "'";
              item.clear();
            }
          }
          if (!trim(item).empty()) {
            EXPECT_NE(prelude.find(" " + trim(item) + " "), std::string::npos) << "'" << trim(item) << "'";
          }
          continue;
        }
        if (cur_file >= 0) {  // after the first #line: the compiler's numbering is the map's
          EXPECT_EQ(v.map.files()[static_cast<std::size_t>(cur_file)], loc.file) << "line " << i + 1;
          EXPECT_EQ(cur_line, loc.line) << "line " << i + 1 << ": " << l;
        }
        const auto& src = source_lines(loc.file);
        ASSERT_GE(loc.line, 1);
        ASSERT_LE(static_cast<std::size_t>(loc.line), src.size()) << loc.file;
        EXPECT_NE(src[static_cast<std::size_t>(loc.line - 1)].find(trim(l)), std::string::npos)
            << loc.file << ":" << loc.line << " is '" << src[static_cast<std::size_t>(loc.line - 1)] << "', kept '" << l << "'";
      }
    }
}

EShLanguage language(Stage s) { return s == Stage::Vertex ? EShLangVertex : EShLangFragment; }

// glslang's first "S:N" for the injected name, from the text as written (#line included).
bool located_error(const Target& t, Stage st, const std::string& text, int* file, int* line) {
  glslang_init();
  glslang::TShader sh(language(st));
  const char* src = text.c_str();
  sh.setStrings(&src, 1);
  sh.parse(GetDefaultResources(), t.es ? 100 : 110, false, static_cast<EShMessages>(EShMsgDefault | EShMsgEnhanced));
  std::smatch m;
  std::string log = sh.getInfoLog();
  static const std::regex re(R"(ERROR: (\d+):(\d+): 'sk_injected_error')");
  if (!std::regex_search(log, m, re)) return false;
  *file = std::stoi(m[1]);
  *line = std::stoi(m[2]);
  return true;
}

TEST(stripPrograms, AnErrorInAKeptLineIsReportedAtItsModuleLine) {
  int checked = 0;
  for (const auto& p : stripped_programs())
    for (std::size_t s = 0; s < p.full.size(); ++s) {
      SCOPED_TRACE(where(p, s));
      const Variant& v = p.stripped[s];
      auto lines = lines_of(v.text), plain = lines_of(v.text_plain);
      // Statements inside function bodies of the modules (and one-line functions).
      // (A struct's member declarations end with ';' at depth 1 too: not statements.)
      std::vector<std::size_t> candidates;
      int depth = 0;
      bool in_struct = false;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string t = trim(lines[i]);
        if (depth == 0 && t.rfind("struct ", 0) == 0) in_struct = true;
        bool one_line = depth == 0 && t.find('{') != std::string::npos && t.back() == '}';
        if (((depth > 0 && !in_struct && !t.empty() && t.back() == ';') || one_line) && t[0] != '#' &&
            v.map.lookup(static_cast<int>(i) + 1)->file != v.map.files()[0])
          candidates.push_back(i);
        for (char c : lines[i]) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
        if (depth == 0) in_struct = false;
      }
      ASSERT_FALSE(candidates.empty());
      for (std::size_t k = 0; k < 4; ++k) {
        std::size_t i = candidates[k * (candidates.size() - 1) / 3];
        SourceLoc want = *v.map.lookup(static_cast<int>(i) + 1);
        auto join = [&](std::vector<std::string> ls) {
          const std::string bad = " sk_injected_error = 1.0; ";
          if (ls[i].back() == '}') ls[i].insert(ls[i].size() - 1, bad);
          else ls[i] += bad;
          std::string o;
          for (const auto& l : ls) o += l + "\n";
          return o;
        };
        int file = -1, line = -1;
        ASSERT_TRUE(located_error(v.target, v.stage, join(lines), &file, &line)) << lines[i];
        EXPECT_EQ(v.map.files()[static_cast<std::size_t>(file)], want.file) << lines[i];
        EXPECT_EQ(line, want.line) << lines[i];
        // text_plain through the map, as the validators translate messages.
        std::string tp = join(plain);
        GlslangOutcome g = glslang_validate(v.target, {{v.stage, &tp, &v.map, "stage"}}, false);
        bool found = false;
        for (const auto& d : g.diags)
          if (d.message.find("sk_injected_error") != std::string::npos)
            found = found || (d.file == want.file && d.line == want.line);
        EXPECT_TRUE(found) << want.file << ":" << want.line;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 25 * 2 * 4);
}

}  // namespace
}  // namespace sk::test
