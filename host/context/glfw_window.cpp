#include "host/context/glfw_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hf::host {
namespace {

/// GLFW's last error of this thread, as one sentence ("no error reported" when none).
std::string glfw_error() {
    const char* description = nullptr;
    if (glfwGetError(&description) == GLFW_NO_ERROR || description == nullptr) {
        return "no error reported";
    }
    return description;
}

void* glfw_loader(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

} // namespace

std::unique_ptr<GlfwWindow> GlfwWindow::create(int width, int height, const std::string& title,
                                               std::string& error) {
    if (glfwInit() != GLFW_TRUE) {
        error = "cannot open a window: " + glfw_error();
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    // The picture is drawn pixel for pixel: no depth, stencil, multisampling or sRGB.
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    GLFWwindow* handle = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (handle == nullptr) {
        error = "cannot open a window: " + glfw_error();
        return nullptr;
    }
    std::unique_ptr<GlfwWindow> window(new GlfwWindow(handle));
    if (!window->make_current(error) || !window->load_functions(error)) {
        error = "cannot open a window: " + error;
        return nullptr;
    }
    return window;
}

GlfwWindow::~GlfwWindow() {
    // GLFW stays initialised until the process ends, as the EGL displays of egl_context.cpp do:
    // glfwTerminate would unload the GL driver, whose own allocations (reachable from it until
    // then) LeakSanitizer would report as leaks.
    glfwDestroyWindow(window_);
}

bool GlfwWindow::make_current(std::string& error) {
    glfwMakeContextCurrent(window_);
    if (glfwGetCurrentContext() != window_) {
        error = "glfwMakeContextCurrent failed: " + glfw_error();
        return false;
    }
    return true;
}

GlLoader GlfwWindow::loader() const { return glfw_loader; }

std::string GlfwWindow::backend() const { return std::string("GLFW ") + glfwGetVersionString(); }

PixelSize GlfwWindow::framebuffer_size() const {
    PixelSize size;
    glfwGetFramebufferSize(window_, &size.width, &size.height);
    return size;
}

PixelSize GlfwWindow::window_size() const {
    PixelSize size;
    glfwGetWindowSize(window_, &size.width, &size.height);
    return size;
}

void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void GlfwWindow::set_should_close(bool close) {
    glfwSetWindowShouldClose(window_, close ? GLFW_TRUE : GLFW_FALSE);
}

void GlfwWindow::set_swap_interval(int interval) { glfwSwapInterval(interval); }

void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }

} // namespace hf::host
