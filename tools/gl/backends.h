// Internal: the two backend factories behind sk::gl::create_context.
#pragma once
#include <memory>
#include <string>

#include "gl/context.h"

namespace sk::gl::detail {

std::unique_ptr<Context> create_osmesa_context(const ContextRequest& request, std::string* error);
std::unique_ptr<Context> create_egl_context(const ContextRequest& request, std::string* error);

}  // namespace sk::gl::detail
