// `shadekit render --config` files (render/render_config.h), read from a file in the private
// temporary folder, merged and applied to the shading state as the command does; and the
// command-line forms of the same values (--uniform, --light-position, --size, colours), fed
// the input's first line; --size is compared with a reading of its own.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "common/diagnostic.h"
#include "fuzz_support.h"
#include "render/render_config.h"

namespace {

// What "WxH" says, read digit by digit: 0 for anything else or a side past 8192 (as
// parse_size_arg documents it: blanks before each number and a sign allowed, nothing after).
std::pair<long, long> size_said(const std::string& s) {
  std::size_t i = 0;
  auto side = [&]() -> long {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    bool neg = i < s.size() && s[i] == '-';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t b = i;
    long v = 0;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i)
      v = std::min(v * 10 + (s[i] - '0'), 100000L);
    return i == b ? 0 : neg ? -v : v;
  };
  long w = side();
  if (i >= s.size() || s[i] != 'x') return {0, 0};
  ++i;
  long h = side();
  if (i != s.size() || w < 1 || w > 8192 || h < 1 || h > 8192) return {0, 0};
  return {w, h};
}

template <class F>
void cli(F&& f) {
  try {
    f();
  } catch (const sk::InputError& e) {
    SKFUZZ_CHECK(!e.diag.message.empty(), "command-line InputError without a message");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::string_view in = skfuzz::as_text(data, size);
  std::filesystem::path p = skfuzz::write_temp("render.toml", in);
  try {
    sk::RenderSettings s = sk::load_render_config(p);
    if (s.size) {
      SKFUZZ_CHECK(s.size->first >= 1 && s.size->first <= 8192 && s.size->second >= 1 &&
                       s.size->second <= 8192, "size out of 1..8192");
    }
    if (s.samples) SKFUZZ_CHECK(*s.samples >= 0 && *s.samples <= 32, "samples out of 0..32");
    if (s.shininess) SKFUZZ_CHECK(*s.shininess >= 0, "negative shininess");
    for (const auto& u : s.uniforms) {
      SKFUZZ_CHECK(!u.values.empty(), "uniform '" + u.name + "' without values");
      for (double v : u.values) SKFUZZ_CHECK(std::isfinite(v), "uniform '" + u.name + "' not finite");
    }
    sk::RenderSettings base;
    sk::merge_settings(base, s);
    SKFUZZ_CHECK(base.uniforms.size() == s.uniforms.size(), "merge_settings lost uniforms");
    sk::ShadingState state;
    sk::apply_settings(base, state);
    SKFUZZ_CHECK(state.lights.size() == 1, "apply_settings: one light");
  } catch (const sk::InputError& e) {
    SKFUZZ_CHECK(!e.diag.message.empty(), "InputError without a message");
    SKFUZZ_CHECK(e.diag.line >= 0 && e.diag.column >= 0, sk::format_gcc(e.diag));
  }
  std::string first(in.substr(0, std::min<std::size_t>(in.find('\n'), 512)));
  cli([&] {
    sk::UniformArg u = sk::parse_uniform_arg(first);
    SKFUZZ_CHECK(!u.name.empty() && !u.values.empty(), "--uniform " + first);
  });
  cli([&] { sk::parse_color_arg("--light-diffuse", first); });
  cli([&] { sk::parse_position_arg("--light-position", first); });
  auto said = size_said(first);
  bool taken = false;
  cli([&] {
    auto [w, h] = sk::parse_size_arg("--size", first);
    SKFUZZ_CHECK(w == said.first && h == said.second,
                 "--size " + first + " read as " + std::to_string(w) + "x" + std::to_string(h));
    taken = true;
  });
  SKFUZZ_CHECK(taken == (said.first != 0), "--size " + first + " refused");
  return 0;
}
