// The generated headers of the bundled programs, behind one table so tests can walk every
// program alike (each header has its own namespace and types).
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "gouraud.h"
#include "lambert.h"
#include "toon.h"
#include "uber-oren-nayar-cook-torrance.h"
#include "uber.h"

namespace sk::engine_test {

struct HeaderMember {
  std::string name;
  std::size_t offset;
};
struct HeaderBlock {
  std::string name;
  unsigned binding;
  std::size_t size;
  std::vector<HeaderMember> members;
};
struct HeaderProgram {
  std::string name;
  std::vector<std::string> targets;
  std::function<std::vector<HeaderBlock>(std::string_view target)> blocks;
  std::function<std::string_view(std::string_view target, bool vertex)> source;
};

#define SK_HEADER_PROGRAM(ns)                                                                   \
  [] {                                                                                          \
    namespace h = shadekit::ns;                                                                 \
    HeaderProgram p;                                                                            \
    p.name = std::string(h::program);                                                           \
    for (auto t : h::targets) p.targets.emplace_back(h::name(t));                               \
    auto find = [](std::string_view n) {                                                        \
      for (auto t : h::targets)                                                                 \
        if (h::name(t) == n) return t;                                                          \
      return h::targets[0];                                                                     \
    };                                                                                          \
    p.blocks = [find](std::string_view target) {                                                \
      std::vector<HeaderBlock> out;                                                             \
      h::BlockList l = h::blocks(find(target));                                                 \
      for (std::size_t i = 0; i < l.size; ++i) {                                                \
        HeaderBlock b{l.data[i].name, l.data[i].binding, l.data[i].size, {}};                   \
        for (std::size_t m = 0; m < l.data[i].member_count; ++m)                                \
          b.members.push_back({l.data[i].members[m].name, l.data[i].members[m].offset});        \
        out.push_back(std::move(b));                                                            \
      }                                                                                         \
      return out;                                                                               \
    };                                                                                          \
    p.source = [find](std::string_view target, bool vertex) {                                   \
      return h::source(find(target), vertex ? h::Stage::vertex : h::Stage::fragment);           \
    };                                                                                          \
    return p;                                                                                   \
  }()

inline const std::vector<HeaderProgram>& header_programs() {
  static const std::vector<HeaderProgram> all = {
      SK_HEADER_PROGRAM(lambert), SK_HEADER_PROGRAM(uber), SK_HEADER_PROGRAM(uber_oren_nayar_cook_torrance),
      SK_HEADER_PROGRAM(gouraud), SK_HEADER_PROGRAM(toon)};
  return all;
}

}  // namespace sk::engine_test
