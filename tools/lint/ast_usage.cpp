// Usage rules on glslang's AST: locals read before written, functions nothing calls, fragment
// inputs nothing reads, vertex outputs the fragment stage lacks, and the package prefix of
// public names in glsl/shadekit/.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <set>

#include "lint/internal.h"

namespace sk::lint {

using namespace glslang;

namespace {

bool in_package_dir(const std::string& file) {
  return file.find("glsl/shadekit/") != std::string::npos || file.rfind("shadekit/", 0) == 0;
}

std::string base_name(const TString& mangled) {
  std::string s = mangled.c_str();
  return s.substr(0, s.find('('));
}

class Usage : public TIntermTraverser {
 public:
  explicit Usage(const StageCtx& c) : TIntermTraverser(true, false, false), c_(c) {}

  std::set<long long> referenced;      // symbols read or written inside functions
  std::set<std::string> called;        // mangled names
  std::vector<TIntermAggregate*> functions;
  std::vector<TIntermSymbol*> globals;  // linker objects

  bool visitAggregate(TVisit, TIntermAggregate* n) override {
    switch (n->getOp()) {
      case EOpLinkerObjects:
        for (auto* s : n->getSequence())
          if (auto* sym = s->getAsSymbolNode()) globals.push_back(sym);
        return false;
      case EOpFunction:
        functions.push_back(n);
        written_.clear();
        reported_.clear();
        return true;
      case EOpFunctionCall: {
        called.insert(n->getName().c_str());
        auto& q = n->getQualifierList();
        auto& s = n->getSequence();
        for (std::size_t i = 0; i < s.size(); ++i) {
          bool out = i < q.size() && (q[i] == EvqOut);
          if (auto* sym = s[i]->getAsSymbolNode(); sym && out) {
            written_.insert(sym->getId());
            referenced.insert(sym->getId());
          } else {
            s[i]->traverse(this);
          }
        }
        return false;
      }
      case EOpModf: case EOpFrexp: {
        auto& s = n->getSequence();
        if (s.size() == 2) {
          s[0]->traverse(this);
          if (auto* sym = s[1]->getAsSymbolNode()) written_.insert(sym->getId());
          else s[1]->traverse(this);
          return false;
        }
        return true;
      }
      default: return true;
    }
  }

  bool visitBinary(TVisit, TIntermBinary* n) override {
    if (n->getOp() != EOpAssign) return true;
    n->getRight()->traverse(this);
    TIntermTyped* l = n->getLeft();
    if (auto* sym = l->getAsSymbolNode()) {
      written_.insert(sym->getId());
      referenced.insert(sym->getId());
      return false;
    }
    // v.x = ...: a partial write counts as a write; the indices are reads.
    TIntermTyped* t = l;
    while (auto* b = t->getAsBinaryNode()) {
      b->getRight()->traverse(this);
      t = b->getLeft();
    }
    if (auto* sym = t->getAsSymbolNode()) {
      written_.insert(sym->getId());
      referenced.insert(sym->getId());
    }
    return false;
  }

  void visitSymbol(TIntermSymbol* s) override {
    referenced.insert(s->getId());
    if (s->getQualifier().storage != EvqTemporary) return;
    if (written_.count(s->getId()) || !reported_.insert(s->getId()).second) return;
    c_.report("uninitialized-local", s->getLoc(),
              "'" + std::string(s->getName().c_str()) + "' is read before anything is written to it");
  }

 private:
  const StageCtx& c_;
  std::set<long long> written_, reported_;
};

}  // namespace

void usage_rules(const StageCtx& c) {
  if (!c.ast || !c.ast->getTreeRoot()) return;
  Usage u(c);
  c.ast->getTreeRoot()->traverse(&u);
  const auto& files = c.v->map.files();
  const std::string entry = files.empty() ? std::string()
                            : files[0].rfind("<shadekit prelude", 0) == 0 && files.size() > 1 ? files[1] : files[0];
  // A library module linted on its own (no main) has no callers to judge by.
  bool has_main = false;
  for (auto* f : u.functions) has_main = has_main || base_name(f->getName()) == "main";
  for (auto* f : u.functions) {
    std::string file;
    int line = 0;
    if (!c.locate(f->getLoc(), &file, &line)) continue;
    std::string name = base_name(f->getName());
    if (name == "main") continue;
    if (file == entry && has_main)
      c.candidate("unused-function", f->getLoc(), "function '" + name + "' is never called",
                  !u.called.count(f->getName().c_str()));
    if (in_package_dir(file) && name.rfind("sk_", 0) != 0)
      c.report("missing-prefix", f->getLoc(), "public function '" + name + "' lacks the sk_ prefix");
  }
  for (auto* g : u.globals) {
    std::string file, name = g->getName().c_str();
    int line = 0, col = 0;
    if (name.rfind("anon@", 0) == 0 || name.rfind("gl_", 0) == 0 || !c.find_decl(name, &file, &line, &col)) continue;
    glslang::TSourceLoc loc = g->getLoc();
    auto q = g->getQualifier().storage;
    (void)loc;
    if (in_package_dir(file) && name.rfind("sk_", 0) != 0 && name.rfind("SK_", 0) != 0)
      c.sink->add("missing-prefix", file, line, col, "public name '" + name + "' lacks the sk_ prefix");
    if (q == EvqVaryingIn && c.v->stage == Stage::Fragment)
      c.sink->candidate("unused-varying", file, line, col, "fragment input '" + name + "' is never read",
                        !u.referenced.count(g->getId()));
    if (q == EvqVaryingOut && c.v->stage == Stage::Vertex && c.frag_inputs)
      c.sink->candidate("unused-varying", file, line, col,
                        "vertex output '" + name + "' is not an input of the fragment stage",
                        !c.frag_inputs->count(name));
  }
}

std::set<std::string> stage_inputs(glslang::TIntermediate* ast) {
  std::set<std::string> out;
  if (!ast || !ast->getTreeRoot()) return out;
  auto* root = ast->getTreeRoot()->getAsAggregate();
  if (!root) return out;
  for (auto* n : root->getSequence())
    if (auto* a = n->getAsAggregate(); a && a->getOp() == EOpLinkerObjects)
      for (auto* s : a->getSequence())
        if (auto* sym = s->getAsSymbolNode(); sym && sym->getQualifier().storage == EvqVaryingIn)
          out.insert(sym->getName().c_str());
  return out;
}

std::vector<std::pair<std::string, glslang::TSourceLoc>> declared_uniforms(glslang::TIntermediate* ast) {
  std::vector<std::pair<std::string, glslang::TSourceLoc>> out;
  if (!ast || !ast->getTreeRoot()) return out;
  auto* root = ast->getTreeRoot()->getAsAggregate();
  if (!root) return out;
  for (auto* n : root->getSequence())
    if (auto* a = n->getAsAggregate(); a && a->getOp() == EOpLinkerObjects)
      for (auto* s : a->getSequence())
        if (auto* sym = s->getAsSymbolNode(); sym && sym->getQualifier().storage == EvqUniform &&
                                              sym->getName().compare(0, 5, "anon@") != 0)
          out.emplace_back(sym->getName().c_str(), sym->getLoc());
  return out;
}

}  // namespace sk::lint
