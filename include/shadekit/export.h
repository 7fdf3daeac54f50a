// SHADEKIT_EXPORT marks what libshadekit.so exports: the library is built with hidden
// visibility, so only the classes and functions carrying it are part of its ABI.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define SHADEKIT_EXPORT __attribute__((visibility("default")))
#else
#define SHADEKIT_EXPORT
#endif
