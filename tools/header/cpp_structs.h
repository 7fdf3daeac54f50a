// The std140 blocks of one target as C++ declarations (see cpp_structs.cpp).
#pragma once
#include <string>
#include <vector>

#include "reflect/reflection.h"

namespace sk {

// Struct types, block structs, static_asserts, a BlockMember table per block and the
// `blocks` list (the header declares BlockMember, BlockInfo and namespace binding first).
std::string cpp_block_structs(const std::vector<ReflectedBlock>& blocks, const std::string& indent);

}  // namespace sk
