#include "tests/gpu/backends.hpp"

#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"

namespace hf::test {

std::string backend_name(Backend backend) { return backend == Backend::Egl ? "egl" : "osmesa"; }

std::unique_ptr<host::GlContext> create_context(Backend backend, std::string& error) {
    return backend == Backend::Egl ? host::create_egl_surfaceless_context(error)
                                   : host::create_osmesa_context(error);
}

} // namespace hf::test
