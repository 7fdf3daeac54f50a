// Filling a program's std140 uniform blocks from values named as GL names their members
// ("sk_LightSource[0].diffuse", "sk_roughness"), through the driver's own introspection
// (GL_UNIFORM_OFFSET, GL_UNIFORM_MATRIX_STRIDE, GL_UNIFORM_ARRAY_STRIDE): the by-name path
// that the generated C++ structs are tested against.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gl/context.h"

namespace sk {

// The buffers of one draw; deleted with this object (after the draw).
class UniformBuffers {
 public:
  explicit UniformBuffers(const gl::Functions& g) : g_(g) {}
  ~UniformBuffers();
  UniformBuffers(const UniformBuffers&) = delete;
  UniformBuffers& operator=(const UniformBuffers&) = delete;
  void add(GLuint b) { ids_.push_back(b); }

 private:
  const gl::Functions& g_;
  std::vector<GLuint> ids_;
};

struct BlockValues {
  std::map<std::string, std::vector<float>> floats;  // matrices column by column
  std::map<std::string, std::vector<int>> ints;
};

// For each active uniform block of program p (current): a buffer with every member found in
// values written at the driver's offsets (others zero), bound at the package's binding for
// the block (common/uniform_blocks.h) or the one written in the source. The names used are
// added to *used. False with *error on a value of the wrong size.
bool upload_uniform_blocks(const gl::Functions& g, GLuint p, const BlockValues& values, UniformBuffers* buffers,
                           std::set<std::string>* used, std::string* error);

// Whether program p has any active uniform block.
bool has_uniform_blocks(const gl::Functions& g, GLuint p);

}  // namespace sk
