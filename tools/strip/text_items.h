// The stripper's view of a flattened stage's text: comments removed, preprocessor lines as
// directives, and everything else cut into top-level items (function definitions,
// prototypes, struct and block declarations, variable declarations, precision statements)
// by a small tokenizer with brace matching. glslang's AST says what is used; this says where
// each thing is in the text, so whole items can be kept or dropped.
#pragma once
#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace sk::strip {

enum class ItemKind {
  Function,   // a definition: ... name(...) { ... }
  Struct,     // struct S { ... } [declarators];
  Block,      // [layout(...)] uniform|in|out|buffer B { members } [instance];
  Precision,  // precision highp float;
  Statement,  // anything else ending in ';': variables, prototypes, macro invocations
};

struct Item {
  ItemKind kind = ItemKind::Statement;
  int first_line = 0, last_line = 0;  // 1-based lines of the text
  std::size_t begin = 0, end = 0;     // [begin, end) in TextModel::code
  // Function: its name. Struct and block: the type name. Statement: the identifier before the
  // first top-level '(' (other than layout's), a function's name if this is a prototype.
  std::string name;
  std::vector<std::string> declared;  // declarators: variables, block members and instance
  bool is_const = false;              // a top-level `const` before any initializer
  std::set<std::string> identifiers;  // every identifier in the item
};

struct Directive {
  int first_line = 0, last_line = 0;  // a directive continued with '\' spans several lines
  std::string name;                   // "define", "if", "extension", ...
  std::string macro;                  // define/undef: the macro's name
  std::set<std::string> identifiers;  // in the value (define) or the expression (#if ...)
};

struct TextModel {
  std::vector<std::string> lines;  // per line: the text with comments replaced by a space
  std::string code;                // the lines joined by '\n', directive lines left empty
  std::vector<std::size_t> line_start;  // offset of each line (index 0 = line 1) in code
  std::vector<Item> items;
  std::vector<Directive> directives;
  std::vector<int> directive_of;   // per line (index 0 = line 1): index in directives, or -1
};

// `lines` are the text's lines without their '\n'.
TextModel parse_text(const std::vector<std::string>& lines);

bool is_conditional(const std::string& directive_name);  // if, ifdef, ifndef, elif, else, endif

}  // namespace sk::strip
