#pragma once
// A window with an OpenGL 4.5 core context, made with GLFW (the real-time viewer's front door;
// the headless ones are egl_context.hpp and osmesa_context.hpp). Compiled only when GLFW is
// found (hfsketch_window).

#include <memory>
#include <string>

#include "host/context/gl_context.hpp"

struct GLFWwindow;

namespace hf::host {

/// Size of a framebuffer or window, in pixels.
struct PixelSize {
    int width = 0;
    int height = 0;
};

/// One GLFW window and its GL context, current on the creating thread (which must be the main
/// thread, as GLFW wants). GLFW is initialised by the first create() and stays initialised
/// until the process ends. Destroy GL object handles before the window.
class GlfwWindow final : public GlContext {
  public:
    /// Opens a resizable window of `width` x `height` screen units titled `title` with an
    /// OpenGL 4.5 core context, makes it current and loads the GL functions. Returns nullptr
    /// and sets `error` to "cannot open a window: <GLFW's reason>" when there is no display,
    /// the driver has no 4.5 core context or a GL function does not resolve.
    static std::unique_ptr<GlfwWindow> create(int width, int height, const std::string& title,
                                              std::string& error);

    ~GlfwWindow() override;

    bool make_current(std::string& error) override;
    GlLoader loader() const override;
    std::string backend() const override;

    /// The GLFW handle, for input callbacks and glfwSetWindowUserPointer.
    GLFWwindow* handle() const { return window_; }

    /// Size of the default framebuffer in pixels (0 x 0 while minimised).
    PixelSize framebuffer_size() const;

    /// Size of the window in screen units (cursor positions are in these).
    PixelSize window_size() const;

    /// Sets the window title.
    void set_title(const std::string& title);

    /// Whether the user asked to close the window; set_should_close(true) asks for it.
    bool should_close() const;
    void set_should_close(bool close);

    /// Swap interval: 1 waits for the display's refresh, 0 does not.
    void set_swap_interval(int interval);

    /// Shows the back buffer.
    void swap_buffers();

  private:
    explicit GlfwWindow(GLFWwindow* window) : window_(window) {}

    GLFWwindow* window_;
};

} // namespace hf::host
