#include "host/viewer/viewer.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/vec2.hpp>

#include "host/context/glfw_window.hpp"
#include "host/render/backend_choice.hpp"
#include "host/viewer/camera_controls.hpp"
#include "host/viewer/hot_reload.hpp"
#include "host/viewer/key_bindings.hpp"
#include "host/viewer/key_overlay.hpp"
#include "host/viewer/picture_source.hpp"
#include "host/viewer/presenter.hpp"
#include "host/viewer/screenshot.hpp"
#include "host/viewer/window_title.hpp"

namespace hf::viewer {

namespace {

constexpr int k_exit_failed = 1;
constexpr int k_exit_usage = 2;
/// How long an idle viewer waits for input before it looks at the model file again (seconds).
constexpr double k_idle_wait_seconds = 0.1;

// Set by SIGINT and SIGTERM, read once a frame. A signal handler can reach nothing else, so
// this one flag is process-wide.
volatile std::sig_atomic_t g_stop_requested = 0;

extern "C" void request_stop(int) { g_stop_requested = 1; }

using Clock = std::chrono::steady_clock;

/// "12.3 ms".
std::string milliseconds(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", ms);
    return text;
}

/// What the GLFW callbacks change, reached through glfwGetWindowUserPointer.
struct InputState {
    InputState(render::RenderOptions& viewed, double perspective_fov)
        : options(&viewed), camera(perspective_fov) {}

    render::RenderOptions* options;
    CameraControls camera;
    /// The options changed: draw a new picture.
    bool redraw = true;
    /// The window needs its picture again (exposed), without a new draw.
    bool present = true;
    /// C or F12 was pressed.
    bool screenshot = false;
    /// H shows the list of keys over the picture (not in screenshots).
    bool help = false;
    bool quit = false;
    /// The cursor position of the last cursor event, in framebuffer pixels. Buttons and the
    /// wheel act there: querying the position when their event is handled could give a later
    /// one, and a quick drag would lose its start.
    std::optional<glm::dvec2> cursor;
};

InputState& input_of(GLFWwindow* window) {
    return *static_cast<InputState*>(glfwGetWindowUserPointer(window));
}

/// Framebuffer pixels per screen unit along x and y (they differ on high-density displays).
glm::dvec2 pixels_per_unit(GLFWwindow* window) {
    int window_width = 0;
    int window_height = 0;
    int width = 0;
    int height = 0;
    glfwGetWindowSize(window, &window_width, &window_height);
    glfwGetFramebufferSize(window, &width, &height);
    if (window_width <= 0 || window_height <= 0) {
        return glm::dvec2(1.0);
    }
    return glm::dvec2(static_cast<double>(width) / static_cast<double>(window_width),
                      static_cast<double>(height) / static_cast<double>(window_height));
}

/// Where buttons and the wheel act: the last cursor event's position, or the cursor's position
/// now before the first cursor event.
glm::dvec2 cursor_pixels(GLFWwindow* window) {
    InputState& input = input_of(window);
    if (!input.cursor) {
        double x = 0;
        double y = 0;
        glfwGetCursorPos(window, &x, &y);
        input.cursor = glm::dvec2(x, y) * pixels_per_unit(window);
    }
    return *input.cursor;
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action == GLFW_RELEASE) {
        return;
    }
    InputState& input = input_of(window);
    switch (handle_key(key, action == GLFW_REPEAT, mods, *input.options, input.camera)) {
    case KeyCommand::Redraw:
        input.redraw = true;
        break;
    case KeyCommand::Screenshot:
        input.screenshot = true;
        break;
    case KeyCommand::ToggleHelp:
        input.help = !input.help;
        input.present = true;
        break;
    case KeyCommand::Quit:
        input.quit = true;
        break;
    case KeyCommand::None:
        break;
    }
}

void on_mouse_button(GLFWwindow* window, int button, int action, int mods) {
    const glm::dvec2 at = cursor_pixels(window);
    const int index = button == GLFW_MOUSE_BUTTON_LEFT    ? 0
                      : button == GLFW_MOUSE_BUTTON_RIGHT ? 1
                                                          : -1;
    input_of(window).camera.button(index, action == GLFW_PRESS, (mods & GLFW_MOD_SHIFT) != 0, at.x,
                                   at.y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    InputState& input = input_of(window);
    const glm::dvec2 at = glm::dvec2(x, y) * pixels_per_unit(window);
    input.cursor = at;
    if (input.camera.cursor_moved(at.x, at.y, glfwGetTime(), *input.options)) {
        input.redraw = true;
    }
}

void on_scroll(GLFWwindow* window, double, double steps) {
    const glm::dvec2 at = cursor_pixels(window);
    InputState& input = input_of(window);
    if (input.camera.scrolled(steps, at.x, at.y, glfwGetTime(), *input.options)) {
        input.redraw = true;
    }
}

void on_framebuffer_size(GLFWwindow* window, int, int) { input_of(window).redraw = true; }

void on_refresh(GLFWwindow* window) { input_of(window).present = true; }

/// The viewer of one run: the window, the renderer of the last good model and the loop.
class Viewer {
  public:
    Viewer(const ViewerSettings& settings, ModelWatcher watcher, render::RenderOptions options,
           std::unique_ptr<host::GlfwWindow> window, render::Backend backend,
           std::unique_ptr<PictureSource> pictures, Presenter presenter, KeyOverlay overlay)
        : settings_(settings), watcher_(std::move(watcher)), options_(std::move(options)),
          input_(options_, options_.perspective_fov.value_or(k_default_fov)),
          window_(std::move(window)), backend_(backend), renderer_(std::move(pictures)),
          presenter_(std::move(presenter)), overlay_(std::move(overlay)) {
        title_.model = std::filesystem::path(settings.model_path).filename().string();
    }

    ~Viewer() {
        // GL objects before their context.
        overlay_.reset();
        presenter_.reset();
        renderer_.reset();
    }

    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    /// The loop; returns the exit status.
    int run();

  private:
    /// Draw every frame without waiting for input, so that frame numbers advance steadily.
    bool continuous() const { return settings_.frames > 0 || settings_.screenshot_every > 0; }

    void wait_for_events();
    void poll_model();
    bool draw(bool preview);
    /// The last draw's picture, in colour when it was drawn in colour.
    PresentSource shown_picture() const {
        return shown_in_colour_ ? PresentSource{renderer_->colour_texture(), shown_scale_, true}
                                : PresentSource{renderer_->image_texture(), shown_scale_, false};
    }
    bool write_screenshots();
    void update_title();

    const ViewerSettings& settings_;
    ModelWatcher watcher_;
    render::RenderOptions options_;
    InputState input_;
    std::unique_ptr<host::GlfwWindow> window_;
    render::Backend backend_;
    std::unique_ptr<PictureSource> renderer_;
    std::optional<Presenter> presenter_;
    std::optional<KeyOverlay> overlay_;

    host::PixelSize size_;
    /// Frames shown so far; the frame being made is frame_ after the increment in run().
    long long frame_ = 0;
    /// The next draw is a half-resolution one: a model just reloaded on the cpu.
    bool preview_reload_ = false;
    /// Framebuffer pixels per picture pixel of the last draw (2: half resolution).
    int shown_scale_ = 1;
    /// Whether the last draw was in colour (a model with s, a colour style).
    bool shown_in_colour_ = false;
    TitleStatus title_;
    std::string shown_title_;
    /// Full-resolution draws, the first one's time (llvmpipe compiles the shaders then) and
    /// the total time of the others, for the summary at exit.
    long long full_draws_ = 0;
    double first_draw_ms_ = 0;
    double later_draw_ms_ = 0;
};

void Viewer::wait_for_events() {
    if (continuous() || input_.redraw || input_.screenshot) {
        glfwPollEvents();
    } else if (shown_scale_ > 1) {
        // Wake up when the camera settles, to draw the full-resolution picture.
        glfwWaitEventsTimeout(std::max(0.001, input_.camera.settles_at() - glfwGetTime()));
    } else {
        glfwWaitEventsTimeout(k_idle_wait_seconds);
    }
}

void Viewer::poll_model() {
    std::optional<ModelLoad> load = watcher_.poll();
    if (!load) {
        return;
    }
    // The frame about to be made is the first to show the result.
    const long long frame = frame_ + 1;
    std::cerr << load->diagnostics;
    if (!load->read_error.empty()) {
        std::cerr << "hfsketch view: " << load->read_error << "\n";
    }
    if (load->model) {
        const render::RenderOptions model_options = settings_.model_options(load->model->info);
        // The renderer of the new model's parameters, the viewed options' evaluation.
        render::RenderOptions wanted = options_;
        wanted.params = model_options.params;
        std::string error;
        std::unique_ptr<PictureSource> renderer =
            make_picture_source(backend_, window_->gl(), *load->model, wanted, error);
        if (renderer) {
            renderer_ = std::move(renderer);
            options_.bbox = model_options.bbox;
            options_.params = model_options.params;
            title_.error = false;
            input_.redraw = true;
            // The cpu shows the edit at half resolution first (a quarter of the rays), then
            // refines it, as while the camera moves.
            preview_reload_ = backend_ == render::Backend::Cpu;
            std::cerr << "hfsketch view: frame " << frame << ": reloaded " << watcher_.path()
                      << "\n";
            return;
        }
        std::cerr << "hfsketch view: " << error << "\n";
    }
    title_.error = true;
    std::cerr << "hfsketch view: frame " << frame << ": " << watcher_.path()
              << " has errors; still showing the last good model\n";
}

bool Viewer::draw(bool preview) {
    render::RenderOptions drawn = options_;
    drawn.width = size_.width;
    drawn.height = size_.height;
    const int scale = preview ? 2 : 1;
    if (preview) {
        drawn.width = (size_.width + 1) / 2;
        drawn.height = (size_.height + 1) / 2;
    }
    const Clock::time_point start = Clock::now();
    std::string error;
    if (!renderer_->draw(drawn, error)) {
        std::cerr << "hfsketch view: frame " << frame_ << ": " << error << "\n";
        return false;
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    shown_scale_ = scale;
    shown_in_colour_ = renderer_->picture_in_colour(drawn.style);
    title_.frame_ms = ms;
    title_.preview = preview;
    if (!preview) {
        if (full_draws_ == 0) {
            first_draw_ms_ = ms;
        } else {
            later_draw_ms_ += ms;
        }
        ++full_draws_;
    }
    return true;
}

bool Viewer::write_screenshots() {
    const PresentSource source = shown_picture();
    const std::string pattern =
        settings_.screenshot.empty() ? std::string(k_default_screenshot) : settings_.screenshot;
    const bool last = settings_.frames > 0 && frame_ >= settings_.frames;
    const bool every = settings_.screenshot_every > 0 && frame_ % settings_.screenshot_every == 0;
    if (!input_.screenshot && !every && !(last && !settings_.screenshot.empty())) {
        return true;
    }
    const std::string path = screenshot_path(pattern, frame_);
    std::string error;
    const bool written =
        write_screenshot(*presenter_, source, size_.width, size_.height, path, error);
    if (!written) {
        std::cerr << "hfsketch view: frame " << frame_ << ": " << error << "\n";
    } else if (input_.screenshot) {
        std::cerr << "hfsketch view: wrote " << path << "\n";
    }
    input_.screenshot = false;
    // Only the last frame's screenshot decides the exit status; the others are reported.
    return written || !last;
}

void Viewer::update_title() {
    const std::string title = window_title(options_, title_);
    if (title != shown_title_) {
        window_->set_title(title);
        shown_title_ = title;
    }
}

int Viewer::run() {
    GLFWwindow* handle = window_->handle();
    glfwSetWindowUserPointer(handle, &input_);
    glfwSetKeyCallback(handle, on_key);
    glfwSetMouseButtonCallback(handle, on_mouse_button);
    glfwSetCursorPosCallback(handle, on_cursor);
    glfwSetScrollCallback(handle, on_scroll);
    glfwSetFramebufferSizeCallback(handle, on_framebuffer_size);
    glfwSetWindowRefreshCallback(handle, on_refresh);
    // Continuous runs (tests, benchmarks) do not wait for the display's refresh.
    window_->set_swap_interval(continuous() ? 0 : 1);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);

    int status = 0;
    while (true) {
        wait_for_events();
        if (g_stop_requested != 0 || input_.quit || window_->should_close()) {
            break;
        }
        poll_model();
        const host::PixelSize size = window_->framebuffer_size();
        if (size.width <= 0 || size.height <= 0) {
            // Minimised: nothing to draw until the window is back.
            glfwWaitEventsTimeout(k_idle_wait_seconds);
            continue;
        }
        if (size.width != size_.width || size.height != size_.height) {
            // The picture is the framebuffer, pixel for pixel; its top-left corner stays put.
            size_ = size;
            input_.redraw = true;
        }
        const bool preview =
            !continuous() && (input_.camera.moving(glfwGetTime()) || preview_reload_);
        preview_reload_ = false;
        const bool redraw = continuous() || input_.redraw || (shown_scale_ > 1 && !preview);
        if (!redraw && !input_.present && !input_.screenshot) {
            update_title();
            continue;
        }
        ++frame_;
        input_.redraw = false;
        input_.present = false;
        if (redraw && !draw(preview)) {
            status = k_exit_failed;
            break;
        }
        presenter_->draw_to_window(shown_picture(), size_.width, size_.height);
        if (input_.help) {
            overlay_->draw(size_.width, size_.height);
        }
        if (!write_screenshots()) {
            status = k_exit_failed;
            break;
        }
        window_->swap_buffers();
        update_title();
        if (settings_.frames > 0 && frame_ >= settings_.frames) {
            break;
        }
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (full_draws_ > 0) {
        std::cerr << "hfsketch view: " << frame_ << " frames; full-resolution draws at "
                  << size_.width << "x" << size_.height << ": first "
                  << milliseconds(first_draw_ms_);
        if (full_draws_ > 1) {
            std::cerr << ", then "
                      << milliseconds(later_draw_ms_ / static_cast<double>(full_draws_ - 1))
                      << " on average over " << full_draws_ - 1;
        }
        std::cerr << "\n";
    }
    return status;
}

} // namespace

int run_viewer(const ViewerSettings& settings) {
    ModelWatcher watcher(settings.model_path, settings.compile);
    // --backend auto checks the GLSL once the gpu is chosen (glslang takes 0.5 s over a model
    // that goes to the cpu); the cpu needs none.
    if (settings.backend != render::Backend::Gpu) {
        watcher.set_glsl(!settings.backend.has_value(), false);
    }
    ModelLoad first = watcher.load();
    std::cerr << first.diagnostics;
    if (!first.read_error.empty()) {
        std::cerr << "hfsketch view: " << first.read_error << "\n";
        return k_exit_usage;
    }
    if (!first.model) {
        return k_exit_failed;
    }
    render::RenderOptions options = settings.model_options(first.model->info);
    std::string error;
    std::unique_ptr<host::GlfwWindow> window =
        host::GlfwWindow::create(options.width, options.height, "hfsketch view", error);
    if (!window) {
        std::cerr << "hfsketch view: " << error << "\n";
        return k_exit_failed;
    }
    std::cerr << "hfsketch view: " << window->describe() << "\n";
    render::Backend backend = render::Backend::Gpu;
    if (settings.backend) {
        backend = *settings.backend;
    } else {
        const render::BackendChoice choice =
            render::choose_backend(first.model->glsl.size(), window->gl_string(GL_RENDERER));
        backend = choice.backend;
        if (backend == render::Backend::Cpu) {
            std::cerr << "hfsketch view: --backend auto: " << choice.reason << "\n";
            watcher.set_glsl(false, false);
        } else {
            watcher.set_glsl(true, settings.compile.validate_glsl);
            if (settings.compile.validate_glsl && !validate_compiled_glsl(*first.model)) {
                std::cerr << "hfsketch view: " << first.model->diagnostics.back().message << "\n";
                return k_exit_failed;
            }
        }
    }
    std::unique_ptr<PictureSource> renderer =
        make_picture_source(backend, window->gl(), *first.model, options, error);
    std::optional<Presenter> presenter;
    std::optional<KeyOverlay> overlay;
    if (renderer) {
        presenter = Presenter::create(window->gl(), error);
    }
    if (presenter) {
        overlay = KeyOverlay::create(window->gl(), error);
    }
    if (!renderer || !presenter || !overlay) {
        std::cerr << "hfsketch view: " << error << "\n";
        return k_exit_failed;
    }
    Viewer viewer(settings, std::move(watcher), std::move(options), std::move(window), backend,
                  std::move(renderer), std::move(*presenter), std::move(*overlay));
    return viewer.run();
}

} // namespace hf::viewer
