// Between the toolchain's own types and the public API's (include/shadekit/shadekit.h), so
// the public headers carry standard library types only.
#pragma once
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "reflect/reflection.h"
#include "shadekit/shadekit.h"

namespace sk::api {

// `strip_prefix`: the in-memory root, taken off file names so messages name the file as
// the caller did.
shadekit::Diagnostic to_public(const sk::Diagnostic& d, const std::string& strip_prefix);
shadekit::Reflection to_public(const sk::ProgramReflection& r);

}  // namespace sk::api
