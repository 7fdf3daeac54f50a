// The line writer shared by the variant generator and the stripper (strip/): it appends one
// line at a time to a Variant's text, text_plain and line map, and writes the numeric
// "#line N S" directive before each source line that does not continue the previous one.
// Header-only so both stages use one definition of the #line convention.
#pragma once
#include <fmt/format.h>

#include <string>

#include "generate/variant.h"

namespace sk {

class LineWriter {
 public:
  // `generated_file` is the map index of the generated text (the prelude): its lines are
  // numbered in the order they are written, directives included, so no two share a number.
  // The variant's target must be set: it decides how "#line N" numbers the next line.
  LineWriter(Variant* v, int generated_file)
      : v_(v), gen_(generated_file), bias_(v->target.line_directive_names_next_line() ? 0 : 1) {}

  // A line of generated text (#version, prelude macros and declarations).
  void generated(const std::string& line) {
    v_->text += line + "\n";
    v_->text_plain += line + "\n";
    v_->map.append(gen_, ++gen_line_);
  }

  // A source line where the compiler numbers lines physically (before the first directive,
  // as the hoisted #extension lines are): no #line, the map alone translates it.
  void source(int file, int line, const std::string& text) {
    v_->text += text + "\n";
    v_->text_plain += text + "\n";
    v_->map.append(file, line);
  }

  // A source line after which compilers report file:line directly: "#line N S" goes before
  // it unless it continues the previous numbered line. S is the file's index in the map's
  // "files" list; below desktop 330 the line after "#line N" is N+1, hence the bias.
  void numbered(int file, int line, const std::string& text) {
    if (file != prev_file_ || line != prev_line_ + 1) directive(fmt::format("#line {} {}", line - bias_, file));
    source(file, line, text);
    prev_file_ = file;
    prev_line_ = line;
  }

 private:
  // Present in text, blank in text_plain, so both have the same lines.
  void directive(const std::string& line) {
    v_->text += line + "\n";
    v_->text_plain += "\n";
    v_->map.append(gen_, ++gen_line_);
  }

  Variant* v_;
  int gen_;
  int bias_;
  int gen_line_ = 0;
  int prev_file_ = -1, prev_line_ = -1;
};

}  // namespace sk
