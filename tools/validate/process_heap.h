// For a process of this toolchain's own (the Mesa validator's child, a build worker), never
// for the process of whoever calls the library: glibc's heap in 2 MiB pages.
//
// Page faults are dear on this project's machines (about 8 us each, in a virtual machine), and
// a fresh process that parses shaders or loads Mesa takes thousands of them: with its heap in
// transparent huge pages (THP in madvise mode, as Debian 12 has it) it takes a tenth as many
// for its allocations, which made a build worker's glslang work about a third faster. Where
// THP is off this costs nothing; under a sanitizer's malloc (which does not grow the heap with
// brk) it does nothing.
#pragma once

namespace sk {

void heap_in_huge_pages();

}  // namespace sk
