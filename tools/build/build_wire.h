// What a build worker process sends back to the parent (build/process_build.h): the parts of
// a BuildJob that validation and finish_program make, in a byte format both sides share
// (same binary, same machine, so integers go as they lie in memory). Every field of
// ProgramBuild, Variant and ProgramReflection that a build can set travels; a field added to
// one of them must be added here too, or -j N would drop it (build_wire.cpp checks the sizes).
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "build/package_build.h"

namespace sk::build_wire {

class Out {
 public:
  void u32(std::uint32_t v) { pod(v); }
  void i64(std::int64_t v) { pod(v); }
  void f64(double v) { pod(v); }
  void str(const std::string& s);
  std::string& bytes() { return b_; }

 private:
  template <class T>
  void pod(T v) {
    b_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  std::string b_;
};

// Reads what Out wrote; past the end (a message cut short) every read gives a zero value and
// ok() turns false.
class In {
 public:
  In(const char* data, std::size_t size) : p_(data), n_(size) {}
  std::uint32_t u32() { return pod<std::uint32_t>(); }
  std::int64_t i64() { return pod<std::int64_t>(); }
  double f64() { return pod<double>(); }
  std::string str();
  bool ok() const { return ok_; }
  bool at_end() const { return at_ == n_; }

 private:
  template <class T>
  T pod() {
    T v{};
    if (n_ - at_ < sizeof v) return ok_ = false, at_ = n_, v;
    std::memcpy(&v, p_ + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  const char* p_;
  std::size_t n_, at_ = 0;
  bool ok_ = true;
};

void put_diags(Out& o, const std::vector<Diagnostic>& ds);
std::vector<Diagnostic> get_diags(In& i);
void put_words(Out& o, const std::vector<std::vector<std::uint32_t>>& w);
std::vector<std::vector<std::uint32_t>> get_words(In& i);

// One job's validation and outputs (everything but the generated stages the parent made
// itself, which come back only when stripped): pb's results and the diagnostics the job
// added after generation's (those from index `from` of diags).
void put_result(Out& o, const ProgramBuild& pb, const std::vector<Diagnostic>& diags, std::size_t from);
// Into the parent's pb and diags (generation's already there). False when cut short.
bool get_result(In& i, ProgramBuild* pb, std::vector<Diagnostic>* diags);

}  // namespace sk::build_wire
