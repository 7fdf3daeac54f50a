// The driver side of the Mesa validator: compiles and links a variant's stages in a Mesa
// context of the right profile (compatibility 4.5 for 1.20 and *compat targets, core 4.5 for
// core targets, GLES 3.2 through EGL for ES targets) and, when asked, counts the NIR
// instructions Mesa hands to the driver (ST_DEBUG=nir, read once per process when its first
// context is made). MesaValidator (mesa_check.h) runs it in a child process.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/target.h"
#include "validate/check.h"

namespace sk {
namespace gl {
class Context;
}

struct MesaStage {
  Stage stage;
  std::string text;
};

// What the driver said, before the logs are mapped back to module:line (mesa_check.cpp).
struct MesaRaw {
  Check status = Check::Skipped;
  std::string note;                       // why it was skipped
  std::string renderer;                   // GL_RENDERER of the context used
  std::vector<std::string> compile_logs;  // one per stage
  std::string link_log;
  std::string failure;                    // "compile (stage N)", "link", ""
  std::vector<long> nir_instructions;     // per stage, -1 where not counted
};

class MesaWorker {
 public:
  explicit MesaWorker(bool count_nir);
  ~MesaWorker();
  MesaRaw compile(const Target& t, const std::vector<MesaStage>& stages);
  // Makes the context that compiles target t now (ahead of the first compile for it).
  void prepare(const Target& t);

 private:
  struct Slot {
    std::unique_ptr<gl::Context> ctx;
    std::string error;
    bool tried = false;
  };
  gl::Context* context_for(const Target& t, std::string* why);
  std::map<int, Slot> slots_;  // 0 compat, 1 core, 2 ES
  bool count_nir_;
};

// Instructions of each shader in Mesa's NIR printout (ST_DEBUG=nir), in the order printed,
// with the stage each belongs to: lines that define an SSA value or call an intrinsic inside a
// function body (declarations, blocks, control flow and comments are not instructions).
struct NirShaderCount {
  std::string stage;  // "VERTEX", "FRAGMENT", ... (Mesa's gl_shader_stage name)
  long instructions;
};
std::vector<NirShaderCount> count_nir_instructions(const std::string& printout);

}  // namespace sk
