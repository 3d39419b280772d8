#include "host/context/osmesa_context.hpp"

#include <cstdint>
#include <vector>

#include <GL/osmesa.h>

namespace hf::host {
namespace {

/// Side of the default framebuffer, which nothing draws into.
constexpr int k_buffer_size = 16;

void* osmesa_loader(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

/// An OSMesa context and the buffer it is current on; destroys the context when destroyed.
class OsmesaContext final : public GlContext {
  public:
    explicit OsmesaContext(OSMesaContext context)
        : context_(context),
          buffer_(static_cast<std::size_t>(k_buffer_size * k_buffer_size * 4), 0) {}

    ~OsmesaContext() override {
        if (OSMesaGetCurrentContext() == context_) {
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        }
        OSMesaDestroyContext(context_);
    }

    /// Makes the context current and loads the GL functions.
    bool initialise(std::string& error) { return make_current(error) && load_functions(error); }

    bool make_current(std::string& error) override {
        if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, k_buffer_size,
                              k_buffer_size) != GL_TRUE) {
            error = "OSMesaMakeCurrent failed";
            return false;
        }
        return true;
    }

    GlLoader loader() const override { return osmesa_loader; }

    std::string backend() const override { return "OSMesa"; }

  private:
    OSMesaContext context_;
    std::vector<std::uint8_t> buffer_;
};

} // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::string& error) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    OSMesaContext osmesa = OSMesaCreateContextAttribs(attributes, nullptr);
    if (osmesa == nullptr) {
        error = "no GL context available: OSMesaCreateContextAttribs(OpenGL 4.5 core) failed";
        return nullptr;
    }
    auto context = std::make_unique<OsmesaContext>(osmesa);
    std::string why;
    if (!context->initialise(why)) {
        error = "no GL context available: OSMesa: " + why;
        return nullptr;
    }
    return context;
}

} // namespace hf::host
