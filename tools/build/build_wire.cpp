#include "build/build_wire.h"

#include <algorithm>
#include <filesystem>
#include <utility>

namespace sk::build_wire {

#if defined(__x86_64__) && defined(__GLIBCXX__)
// A tripwire for the note in build_wire.h: a new field changes a size; send it too (put_* and
// get_* below), then update the number.
static_assert(sizeof(ProgramBuild) == 576, "ProgramBuild changed: update build_wire.cpp");
static_assert(sizeof(Variant) == 208, "Variant changed: update build_wire.cpp");
static_assert(sizeof(ProgramReflection) == 328, "ProgramReflection changed: update build_wire.cpp");
static_assert(sizeof(ReflectedBlock) == 120, "ReflectedBlock changed: update build_wire.cpp");
static_assert(sizeof(ReflectedMember) == 88, "ReflectedMember changed: update build_wire.cpp");
static_assert(sizeof(LayoutType) == 120, "LayoutType changed: update build_wire.cpp");
static_assert(sizeof(LayoutType::Field) == 168, "LayoutType::Field changed: update build_wire.cpp");
static_assert(sizeof(ReflectedVariable) == 80, "ReflectedVariable changed: update build_wire.cpp");
static_assert(sizeof(ReflectedVarying) == 72, "ReflectedVarying changed: update build_wire.cpp");
static_assert(sizeof(Selector) == 56, "Selector changed: update build_wire.cpp");
static_assert(sizeof(Diagnostic) == 112, "Diagnostic changed: update build_wire.cpp");
#endif

void Out::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  b_.append(s);
}

std::string In::str() {
  std::uint32_t n = u32();
  if (n_ - at_ < n) return ok_ = false, at_ = n_, std::string();
  std::string s(p_ + at_, n);
  at_ += n;
  return s;
}

namespace {

void put_int(Out& o, long v) { o.i64(v); }
int get_int(In& i) { return static_cast<int>(i.i64()); }

template <class T, class F>
void put_list(Out& o, const std::vector<T>& v, F put) {
  o.u32(static_cast<std::uint32_t>(v.size()));
  for (const auto& x : v) put(o, x);
}

template <class T, class F>
std::vector<T> get_list(In& i, F get) {
  std::vector<T> v(i.u32());
  for (auto& x : v) {
    if (!i.ok()) return {};
    x = get(i);
  }
  return v;
}

void put_pair(Out& o, const std::pair<std::string, std::string>& p) {
  o.str(p.first);
  o.str(p.second);
}
std::pair<std::string, std::string> get_pair(In& i) {
  std::string a = i.str();
  return {a, i.str()};
}

void put_target(Out& o, const Target& t) {
  o.i64(t.version);
  o.u32(static_cast<std::uint32_t>(t.es) | static_cast<std::uint32_t>(t.compat) << 1);
}
Target get_target(In& i) {
  Target t;
  t.version = get_int(i);
  std::uint32_t f = i.u32();
  t.es = f & 1;
  t.compat = f & 2;
  return t;
}

void put_diag(Out& o, const Diagnostic& d) {
  o.str(d.file);
  put_int(o, d.line);
  put_int(o, d.column);
  put_int(o, static_cast<int>(d.severity));
  o.str(d.message);
  o.str(d.origin);
}
Diagnostic get_diag(In& i) {
  Diagnostic d;
  d.file = i.str();
  d.line = get_int(i);
  d.column = get_int(i);
  d.severity = static_cast<Severity>(get_int(i));
  d.message = i.str();
  d.origin = i.str();
  return d;
}

// The map as its files and, per output line, the file and line it comes from: appended in
// order they make the same segments again.
void put_map(Out& o, const LineMap& m) {
  put_list(o, m.files(), [](Out& x, const std::string& f) { x.str(f); });
  o.u32(static_cast<std::uint32_t>(m.output_lines()));
  for (int l = 1; l <= m.output_lines(); ++l) {
    std::optional<SourceLoc> at = m.lookup(l);
    const auto& files = m.files();
    auto idx = at ? std::find(files.begin(), files.end(), at->file) - files.begin() : 0;
    put_int(o, static_cast<long>(idx));
    put_int(o, at ? at->line : 0);
  }
}
LineMap get_map(In& i) {
  LineMap m;
  for (const auto& f : get_list<std::string>(i, [](In& x) { return x.str(); })) m.add_file(f);
  std::uint32_t lines = i.u32();
  for (std::uint32_t l = 0; l < lines && i.ok(); ++l) {
    int file = get_int(i);
    m.append(file, get_int(i));
  }
  return m;
}

void put_variant(Out& o, const Variant& v) {
  put_target(o, v.target);
  put_int(o, static_cast<int>(v.stage));
  o.str(v.text);
  o.str(v.text_plain);
  put_map(o, v.map);
  put_list(o, v.dependencies, [](Out& x, const std::filesystem::path& p) { x.str(p.string()); });
  put_list(o, v.macros, put_pair);
  put_diags(o, v.diags);
}
Variant get_variant(In& i) {
  Variant v;
  v.target = get_target(i);
  v.stage = static_cast<Stage>(get_int(i));
  v.text = i.str();
  v.text_plain = i.str();
  v.map = get_map(i);
  v.dependencies = get_list<std::filesystem::path>(i, [](In& x) { return std::filesystem::path(x.str()); });
  v.macros = get_list<std::pair<std::string, std::string>>(i, get_pair);
  v.diags = get_diags(i);
  return v;
}

void put_layout(Out& o, const LayoutType& t);
LayoutType get_layout(In& i);

void put_field(Out& o, const LayoutType::Field& f) {
  o.str(f.name);
  put_layout(o, f.type);
  for (int v : {f.array_size, f.offset, f.array_stride}) put_int(o, v);
}
LayoutType::Field get_field(In& i) {
  LayoutType::Field f;
  f.name = i.str();
  f.type = get_layout(i);
  f.array_size = get_int(i);
  f.offset = get_int(i);
  f.array_stride = get_int(i);
  return f;
}

void put_layout(Out& o, const LayoutType& t) {
  put_int(o, static_cast<int>(t.kind));
  o.str(t.glsl);
  o.str(t.scalar);
  for (int v : {t.components, t.columns, t.size, t.align, t.matrix_stride}) put_int(o, v);
  put_list(o, t.fields, put_field);
}
LayoutType get_layout(In& i) {
  LayoutType t;
  t.kind = static_cast<LayoutType::Kind>(get_int(i));
  t.glsl = i.str();
  t.scalar = i.str();
  for (int* v : {&t.components, &t.columns, &t.size, &t.align, &t.matrix_stride}) *v = get_int(i);
  t.fields = get_list<LayoutType::Field>(i, get_field);
  return t;
}

void put_member(Out& o, const ReflectedMember& m) {
  o.str(m.name);
  o.str(m.type);
  for (int v : {m.offset, m.size, m.array_size, m.array_stride, m.matrix_stride, int(m.row_major)}) put_int(o, v);
}
ReflectedMember get_member(In& i) {
  ReflectedMember m;
  m.name = i.str();
  m.type = i.str();
  for (int* v : {&m.offset, &m.size, &m.array_size, &m.array_stride, &m.matrix_stride}) *v = get_int(i);
  m.row_major = get_int(i) != 0;
  return m;
}

void put_block(Out& o, const ReflectedBlock& b) {
  o.str(b.name);
  for (int v : {b.binding, int(b.binding_in_source), b.size, b.buffer_size}) put_int(o, v);
  put_list(o, b.stages, [](Out& x, const std::string& s) { x.str(s); });
  put_list(o, b.members, put_member);
  put_list(o, b.layout, put_field);
}
ReflectedBlock get_block(In& i) {
  ReflectedBlock b;
  b.name = i.str();
  b.binding = get_int(i);
  b.binding_in_source = get_int(i) != 0;
  b.size = get_int(i);
  b.buffer_size = get_int(i);
  b.stages = get_list<std::string>(i, [](In& x) { return x.str(); });
  b.members = get_list<ReflectedMember>(i, get_member);
  b.layout = get_list<LayoutType::Field>(i, get_field);
  return b;
}

void put_variable(Out& o, const ReflectedVariable& v) {
  o.str(v.name);
  o.str(v.type);
  put_int(o, v.array_size);
  put_int(o, v.location ? 1 : 0);
  put_int(o, v.location.value_or(0));
}
ReflectedVariable get_variable(In& i) {
  ReflectedVariable v;
  v.name = i.str();
  v.type = i.str();
  v.array_size = get_int(i);
  bool has = get_int(i) != 0;
  int loc = get_int(i);
  if (has) v.location = loc;
  return v;
}

void put_varying(Out& o, const ReflectedVarying& v) {
  o.str(v.name);
  o.str(v.type);
  put_int(o, v.array_size);
  put_int(o, v.read_by_fragment);
}
ReflectedVarying get_varying(In& i) {
  ReflectedVarying v;
  v.name = i.str();
  v.type = i.str();
  v.array_size = get_int(i);
  v.read_by_fragment = get_int(i) != 0;
  return v;
}

void put_selector(Out& o, const Selector& s) {
  o.str(s.uniform);
  put_list(o, s.values, [](Out& x, const std::pair<std::string, int>& p) { x.str(p.first), put_int(x, p.second); });
}
Selector get_selector(In& i) {
  Selector s;
  s.uniform = i.str();
  s.values = get_list<std::pair<std::string, int>>(i, [](In& x) {
    std::string n = x.str();
    return std::pair<std::string, int>(n, get_int(x));
  });
  return s;
}

void put_reflection(Out& o, const ProgramReflection& r) {
  o.str(r.program);
  put_target(o, r.target);
  o.str(r.version_line);
  for (const auto* v : {&r.attributes, &r.outputs, &r.uniforms, &r.samplers}) put_list(o, *v, put_variable);
  put_list(o, r.varyings, put_varying);
  put_list(o, r.blocks, put_block);
  put_list(o, r.selectors, put_selector);
  put_list(o, r.defines, put_pair);
  o.str(r.glslang);
  o.str(r.mesa);
}
ProgramReflection get_reflection(In& i) {
  ProgramReflection r;
  r.program = i.str();
  r.target = get_target(i);
  r.version_line = i.str();
  for (auto* v : {&r.attributes, &r.outputs, &r.uniforms, &r.samplers}) *v = get_list<ReflectedVariable>(i, get_variable);
  r.varyings = get_list<ReflectedVarying>(i, get_varying);
  r.blocks = get_list<ReflectedBlock>(i, get_block);
  r.selectors = get_list<Selector>(i, get_selector);
  r.defines = get_list<std::pair<std::string, std::string>>(i, get_pair);
  r.glslang = i.str();
  r.mesa = i.str();
  return r;
}

}  // namespace

void put_diags(Out& o, const std::vector<Diagnostic>& ds) { put_list(o, ds, put_diag); }
std::vector<Diagnostic> get_diags(In& i) { return get_list<Diagnostic>(i, get_diag); }

void put_words(Out& o, const std::vector<std::vector<std::uint32_t>>& w) {
  put_list(o, w, [](Out& x, const std::vector<std::uint32_t>& words) {
    x.str(std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(std::uint32_t)));
  });
}
std::vector<std::vector<std::uint32_t>> get_words(In& i) {
  return get_list<std::vector<std::uint32_t>>(i, [](In& x) {
    std::string b = x.str();
    std::vector<std::uint32_t> words(b.size() / sizeof(std::uint32_t));
    if (!words.empty()) std::memcpy(words.data(), b.data(), words.size() * sizeof(std::uint32_t));
    return words;
  });
}

void put_result(Out& o, const ProgramBuild& pb, const std::vector<Diagnostic>& diags, std::size_t from) {
  put_int(o, static_cast<int>(pb.glslang));
  put_int(o, static_cast<int>(pb.mesa));
  o.str(pb.mesa_note);
  // Stripped: the stages written are new, and the full ones are those the parent generated.
  put_int(o, pb.full.empty() ? 0 : 1);
  if (!pb.full.empty()) put_list(o, pb.stages, put_variant);
  put_words(o, pb.spirv);
  put_words(o, pb.vulkan_spirv);
  put_int(o, pb.reflection ? 1 : 0);
  if (pb.reflection) put_reflection(o, *pb.reflection);
  put_list(o, pb.nir_instructions, put_int);
  o.str(pb.mesa_renderer);
  o.f64(pb.milliseconds);
  put_diags(o, std::vector<Diagnostic>(diags.begin() + static_cast<std::ptrdiff_t>(from), diags.end()));
}

bool get_result(In& i, ProgramBuild* pb, std::vector<Diagnostic>* diags) {
  pb->glslang = static_cast<Check>(get_int(i));
  pb->mesa = static_cast<Check>(get_int(i));
  pb->mesa_note = i.str();
  if (get_int(i)) {
    pb->full = std::move(pb->stages);
    pb->stages = get_list<Variant>(i, get_variant);
  }
  pb->spirv = get_words(i);
  pb->vulkan_spirv = get_words(i);
  if (get_int(i)) pb->reflection = get_reflection(i);
  pb->nir_instructions = get_list<long>(i, [](In& x) { return static_cast<long>(x.i64()); });
  pb->mesa_renderer = i.str();
  pb->milliseconds = i.f64();
  auto more = get_diags(i);
  diags->insert(diags->end(), more.begin(), more.end());
  return i.ok();
}

}  // namespace sk::build_wire
