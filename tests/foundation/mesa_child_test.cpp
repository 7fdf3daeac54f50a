// The Mesa validator runs the driver in a child process: this process never makes a GL
// context (so GPU work forked afterwards still runs), a killed driver costs one diagnostic and
// the next program gets a fresh child, and Mesa's NIR printout gives instruction counts.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <string>

#include "gl/context.h"
#include "run/gpu_batch.h"
#include "validate/mesa_check.h"
#include "validate/mesa_worker.h"

namespace {

const char* kVert = "#version 450 core\nin vec4 p;\nvoid main() { gl_Position = p; }\n";
const char* kFrag = "#version 450 core\nout vec4 c;\nuniform vec4 u;\nvoid main() { c = u * 2.0; }\n";
const char* kBigFrag =
    "#version 450 core\nout vec4 c;\nuniform vec4 u;\nvoid main() {\n"
    "  vec4 x = u;\n  for (int i = 0; i < 4; ++i) x = sin(x) * cos(x + float(i));\n  c = x;\n}\n";
const char* kBadFrag = "#version 450 core\nout vec4 c;\nvoid main() { c = undefined_name; }\n";

sk::MesaOutcome validate(sk::MesaValidator& m, const std::string& vs, const std::string& fs) {
  std::vector<sk::StageText> st = {{sk::Stage::Vertex, &vs, nullptr, "t.vert"},
                                   {sk::Stage::Fragment, &fs, nullptr, "t.frag"}};
  return m.validate(*sk::parse_target("450"), st);
}

TEST(mesaChild, ValidatesInAChildAndLeavesThisProcessWithoutAContext) {
  sk::MesaValidator m;
  sk::MesaOutcome ok = validate(m, kVert, kFrag);
  EXPECT_EQ(ok.status, sk::Check::Pass);
  EXPECT_TRUE(m.isolated());
  EXPECT_GT(m.worker_pid(), 0);
  EXPECT_NE(m.renderer().find("llvmpipe"), std::string::npos) << m.renderer();
  EXPECT_FALSE(sk::gl::process_has_context());
  sk::MesaOutcome bad = validate(m, kVert, kBadFrag);
  EXPECT_EQ(bad.status, sk::Check::Fail);
  ASSERT_FALSE(bad.diags.empty());
  EXPECT_EQ(bad.diags.front().file, "t.frag");
  EXPECT_EQ(bad.diags.front().line, 3);
  // A forked GPU child still gets its own context (it would hang after an in-process one).
  std::vector<sk::GpuJob> jobs(1);
  jobs[0].name = "after validation";
  jobs[0].vertex = "#version 450 core\nin vec4 sk_Vertex;\nvoid main() { gl_Position = sk_Vertex; }\n";
  jobs[0].fragment = "#version 450 core\nout vec4 o;\nvoid main() { o = vec4(0.25, 0.5, 1.0, 2.0); }\n";
  sk::GpuOptions go;
  go.context.profile = sk::gl::Profile::Core;
  go.timeout_seconds = 30;
  sk::GpuRunResult r = sk::run_gpu_jobs(jobs, go);
  ASSERT_TRUE(r.context_ok) << r.context_error;
  ASSERT_TRUE(jobs[0].ok) << jobs[0].error;
  ASSERT_EQ(jobs[0].output.size(), 4u);
  EXPECT_EQ(jobs[0].output[3], 2.0f);
}

TEST(mesaChild, AKilledDriverCostsOneDiagnosticAndTheNextProgramRestarts) {
  sk::MesaValidator m;
  ASSERT_EQ(validate(m, kVert, kFrag).status, sk::Check::Pass);
  int pid = m.worker_pid();
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  sk::MesaOutcome dead = validate(m, kVert, kFrag);
  EXPECT_EQ(dead.status, sk::Check::Fail);
  ASSERT_EQ(dead.diags.size(), 1u);
  EXPECT_NE(dead.diags[0].message.find("Mesa's compiler stopped"), std::string::npos) << dead.diags[0].message;
  sk::MesaOutcome again = validate(m, kVert, kFrag);
  EXPECT_EQ(again.status, sk::Check::Pass);
  EXPECT_NE(m.worker_pid(), pid);
}

TEST(mesaChild, InProcessWhenThisProcessAlreadyHasAContext) {
  std::string err;
  sk::gl::ContextRequest rq;
  auto ctx = sk::gl::create_context(rq, &err);
  ASSERT_TRUE(ctx) << err;
  sk::MesaValidator m;
  EXPECT_EQ(validate(m, kVert, kFrag).status, sk::Check::Pass);
  EXPECT_FALSE(m.isolated());
  EXPECT_EQ(validate(m, kVert, kBadFrag).status, sk::Check::Fail);
}

TEST(mesaChild, CountsNirInstructionsPerStage) {
  sk::MesaOptions o;
  o.count_nir = true;
  sk::MesaValidator m(o);
  sk::MesaOutcome small = validate(m, kVert, kFrag);
  ASSERT_EQ(small.status, sk::Check::Pass);
  ASSERT_EQ(small.nir_instructions.size(), 2u);
  EXPECT_GT(small.nir_instructions[0], 0);
  EXPECT_GT(small.nir_instructions[1], 0);
  sk::MesaOutcome big = validate(m, kVert, kBigFrag);
  ASSERT_EQ(big.status, sk::Check::Pass);
  EXPECT_EQ(big.nir_instructions[0], small.nir_instructions[0]);  // the same vertex stage
  EXPECT_GT(big.nir_instructions[1], small.nir_instructions[1] + 8);
  // Without the option nothing is counted.
  sk::MesaValidator plain;
  sk::MesaOutcome none = validate(plain, kVert, kFrag);
  ASSERT_EQ(none.nir_instructions.size(), 2u);
  EXPECT_EQ(none.nir_instructions[1], -1);
}

TEST(mesaChild, NirPrintoutParser) {
  const char* printout =
      "NIR before handing off to driver:\n"
      "shader: MESA_SHADER_VERTEX\n"
      "decl_var shader_in INTERP_MODE_NONE vec4 p (VERT_ATTRIB_GENERIC0.xyzw, 0, 0)\n"
      "decl_function main (0 params)\n"
      "\n"
      "impl main {\n"
      "\tblock block_0:\n"
      "\t/* preds: */\n"
      "\tvec1 32 ssa_0 = load_const (0x00000000 = 0.000000)\n"
      "\tvec4 32 ssa_1 = intrinsic load_input (ssa_0) (base=0)\n"
      "\tif ssa_0 {\n"
      "\t\tblock block_1:\n"
      "\t\tvec1 32 ssa_2 = fadd ssa_0, ssa_0\n"
      "\t} else {\n"
      "\t\tblock block_2:\n"
      "\t}\n"
      "\tloop {\n"
      "\t\tbreak\n"
      "\t}\n"
      "\tintrinsic store_output (ssa_1, ssa_0) (base=0)\n"
      "\t/* succs: block_3 */\n"
      "\tblock block_3:\n"
      "}\n"
      "NIR before handing off to driver:\n"
      "shader: MESA_SHADER_FRAGMENT\n"
      "impl main {\n"
      "\tblock block_0:\n"
      "\tvec1 32 ssa_0 = load_const (0x3f800000 = 1.000000)\n"
      "}\n";
  auto c = sk::count_nir_instructions(printout);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].stage, "VERTEX");
  EXPECT_EQ(c[0].instructions, 5);  // load_const, load_input, fadd, break, store_output
  EXPECT_EQ(c[1].stage, "FRAGMENT");
  EXPECT_EQ(c[1].instructions, 1);
  EXPECT_TRUE(sk::count_nir_instructions("no shaders here\n").empty());
}

}  // namespace
