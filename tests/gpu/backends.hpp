#pragma once
// The headless context backends the GPU tests run on, as test parameters.

#include <memory>
#include <string>

#include "host/context/gl_context.hpp"

namespace hf::test {

/// A headless context backend: EGL without a surface, or OSMesa.
enum class Backend { Egl, Osmesa };

/// "egl" or "osmesa", for test names.
std::string backend_name(Backend backend);

/// A current context of `backend`, or nullptr with `error` set.
std::unique_ptr<host::GlContext> create_context(Backend backend, std::string& error);

} // namespace hf::test
