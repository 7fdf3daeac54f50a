#include "render/block_upload.h"

#include <fmt/format.h>

#include <cstring>

#include "common/uniform_blocks.h"

namespace sk {

UniformBuffers::~UniformBuffers() {
  if (!ids_.empty()) g_.DeleteBuffers(static_cast<GLsizei>(ids_.size()), ids_.data());
}

bool has_uniform_blocks(const gl::Functions& g, GLuint p) {
  GLint n = 0;
  g.GetProgramiv(p, GL_ACTIVE_UNIFORM_BLOCKS, &n);
  return n > 0;
}

namespace {

struct MemberInfo {
  std::string name;  // without a trailing "[0]"
  GLint type, offset, array_stride, matrix_stride, block;
};

std::vector<MemberInfo> block_members(const gl::Functions& g, GLuint p) {
  GLint n = 0, maxlen = 0;
  g.GetProgramiv(p, GL_ACTIVE_UNIFORMS, &n);
  g.GetProgramiv(p, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxlen);
  std::vector<GLuint> idx(static_cast<std::size_t>(n));
  for (GLint i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = static_cast<GLuint>(i);
  auto query = [&](GLenum what) {
    std::vector<GLint> v(static_cast<std::size_t>(n));
    if (n) g.GetActiveUniformsiv(p, n, idx.data(), what, v.data());
    return v;
  };
  auto block = query(GL_UNIFORM_BLOCK_INDEX), offset = query(GL_UNIFORM_OFFSET),
       astride = query(GL_UNIFORM_ARRAY_STRIDE), mstride = query(GL_UNIFORM_MATRIX_STRIDE);
  std::vector<MemberInfo> out;
  std::vector<char> buf(static_cast<std::size_t>(maxlen) + 1);
  for (GLint i = 0; i < n; ++i) {
    auto k = static_cast<std::size_t>(i);
    if (block[k] < 0) continue;
    GLsizei len = 0;
    GLint size = 0;
    GLenum type = 0;
    g.GetActiveUniform(p, static_cast<GLuint>(i), maxlen + 1, &len, &size, &type, buf.data());
    std::string name(buf.data(), static_cast<std::size_t>(len));
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0) name.resize(name.size() - 3);
    out.push_back({name, static_cast<GLint>(type), offset[k], astride[k], mstride[k], block[k]});
  }
  return out;
}

// (columns, rows) of a float type; (0, 0) for anything else.
std::pair<int, int> float_shape(GLint t) {
  switch (t) {
    case GL_FLOAT: return {1, 1};
    case GL_FLOAT_VEC2: return {1, 2};
    case GL_FLOAT_VEC3: return {1, 3};
    case GL_FLOAT_VEC4: return {1, 4};
    case GL_FLOAT_MAT2: return {2, 2};
    case GL_FLOAT_MAT3: return {3, 3};
    case GL_FLOAT_MAT4: return {4, 4};
    default: return {0, 0};
  }
}

int int_components(GLint t) {
  switch (t) {
    case GL_INT: case GL_BOOL: return 1;
    case GL_INT_VEC2: case GL_BOOL_VEC2: return 2;
    case GL_INT_VEC3: case GL_BOOL_VEC3: return 3;
    case GL_INT_VEC4: case GL_BOOL_VEC4: return 4;
    default: return 0;
  }
}

}  // namespace

bool upload_uniform_blocks(const gl::Functions& g, GLuint p, const BlockValues& values, UniformBuffers* buffers,
                           std::set<std::string>* used, std::string* error) {
  GLint nblocks = 0;
  g.GetProgramiv(p, GL_ACTIVE_UNIFORM_BLOCKS, &nblocks);
  if (nblocks == 0) return true;
  std::vector<std::vector<unsigned char>> data(static_cast<std::size_t>(nblocks));
  for (GLint b = 0; b < nblocks; ++b) {
    GLint size = 0;
    g.GetActiveUniformBlockiv(p, static_cast<GLuint>(b), GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    data[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(size), 0);
  }
  for (const MemberInfo& m : block_members(g, p)) {
    auto& bytes = data[static_cast<std::size_t>(m.block)];
    auto [cols, rows] = float_shape(m.type);
    if (auto f = values.floats.find(m.name); f != values.floats.end() && cols) {
      if (static_cast<int>(f->second.size()) != cols * rows) {
        *error = fmt::format("block member '{}' takes {} floats, {} given", m.name, cols * rows, f->second.size());
        return false;
      }
      // Column c of a matrix at offset + c * matrix stride (column-major, the default).
      for (int c = 0; c < cols; ++c)
        std::memcpy(bytes.data() + m.offset + c * (cols > 1 ? m.matrix_stride : 0),
                    f->second.data() + c * rows, static_cast<std::size_t>(rows) * sizeof(float));
      used->insert(m.name);
    } else if (auto i = values.ints.find(m.name); i != values.ints.end() && int_components(m.type)) {
      if (static_cast<int>(i->second.size()) != int_components(m.type)) {
        *error = fmt::format("block member '{}' takes {} ints, {} given", m.name, int_components(m.type), i->second.size());
        return false;
      }
      std::memcpy(bytes.data() + m.offset, i->second.data(), i->second.size() * sizeof(int));
      used->insert(m.name);
    }
  }
  for (GLint b = 0; b < nblocks; ++b) {
    GLint name_length = 0;
    g.GetActiveUniformBlockiv(p, static_cast<GLuint>(b), GL_UNIFORM_BLOCK_NAME_LENGTH, &name_length);
    std::vector<char> name(static_cast<std::size_t>(name_length) + 1);
    GLsizei len = 0;
    g.GetActiveUniformBlockName(p, static_cast<GLuint>(b), name_length + 1, &len, name.data());
    GLint binding = 0;
    g.GetActiveUniformBlockiv(p, static_cast<GLuint>(b), GL_UNIFORM_BLOCK_BINDING, &binding);
    int pkg = package_block_binding(std::string_view(name.data(), static_cast<std::size_t>(len)));
    // A binding written in the source wins; otherwise the package's (or one past them).
    if (binding == 0 && pkg != 0) {
      binding = pkg >= 0 ? pkg : static_cast<GLint>(std::size(kUniformBlocks)) + b;
      g.UniformBlockBinding(p, static_cast<GLuint>(b), static_cast<GLuint>(binding));
    }
    GLuint buf = 0;
    g.GenBuffers(1, &buf);
    buffers->add(buf);
    g.BindBuffer(GL_UNIFORM_BUFFER, buf);
    const auto& bytes = data[static_cast<std::size_t>(b)];
    g.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_STATIC_DRAW);
    g.BindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(binding), buf);
  }
  g.BindBuffer(GL_UNIFORM_BUFFER, 0);
  return true;
}

}  // namespace sk
