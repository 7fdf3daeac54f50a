// The second validator: compile and link each variant with the real driver (Mesa), in an
// OSMesa (or EGL) context of the right profile: compatibility for 1.20 and *compat targets,
// core 4.5 for core targets, GLES (EGL only) for ES targets.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "validate/check.h"
#include "validate/glslang_check.h"

namespace sk {
namespace gl {
class Context;
}

struct MesaOutcome {
  Check status = Check::Skipped;
  std::string note;  // why it was skipped
  std::vector<Diagnostic> diags;
};

class MesaValidator {
 public:
  MesaValidator();
  ~MesaValidator();
  MesaOutcome validate(const Target& t, const std::vector<StageText>& stages);
  // "llvmpipe (LLVM 15.0.6, 256 bits)" etc. of the last context used; empty if none.
  std::string renderer() const { return renderer_; }

 private:
  struct Slot {
    std::unique_ptr<gl::Context> ctx;
    std::string error;  // why the context could not be made
    bool tried = false;
  };
  gl::Context* context_for(const Target& t, std::string* why);
  std::map<int, Slot> slots_;  // 0 compat, 1 core, 2 ES
  std::string renderer_;
};

}  // namespace sk
