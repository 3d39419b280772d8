#pragma once
// `hfsketch view`: the real-time viewer. A GLFW window shows the GPU renderer's (or the CPU
// reference's, --backend) picture of a
// model, redrawn when the camera, the style or the model file changes (hot reload); the mouse
// and keys are camera_controls.hpp and key_bindings.hpp. README.md, "The viewer", is the
// user's page.

#include <functional>
#include <optional>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::viewer {

/// Screenshot file of the C and F12 keys when --screenshot is not given ("%d": frame number).
inline constexpr const char* k_default_screenshot = "hfsketch_view_%d.png";

/// What `hfsketch view` was asked to do.
struct ViewerSettings {
    /// The model file, watched for changes.
    std::string model_path;
    /// How the model is compiled (the object to pick).
    CompileOptions compile;
    /// The render options of the command line for a model with this metadata (its bbox and
    /// parameters where the command line gives none); called again after each reload. Must not
    /// throw: the command line is checked before the viewer starts. The size is the window's.
    std::function<render::RenderOptions(const ModelInfo&)> model_options;
    /// Where the pictures are drawn: the GPU renderer or the CPU reference; none (--backend
    /// auto): the gpu, but the cpu where the window's GL is a software rasteriser and the
    /// model's GLSL is over render::k_software_glsl_limit (render::choose_backend).
    std::optional<render::Backend> backend;
    /// Screenshot file, "%d" replaced by the frame number; empty: k_default_screenshot.
    std::string screenshot;
    /// Draw this many frames, write the last to `screenshot` and exit; 0: run until closed.
    long long frames = 0;
    /// Also write every K-th frame to `screenshot`; 0: only on C / F12 (and the last of
    /// `frames`).
    long long screenshot_every = 0;
};

/// Opens the window and runs until it is closed (Esc, Q, the window's close button, SIGINT or
/// SIGTERM) or `frames` frames were drawn. Prints diagnostics and one line per event
/// ("hfsketch view: frame F: reloaded M", "... M has errors; still showing the last good
/// model", "wrote FILE") on standard error. Returns the exit status: 0 closed, 1 the model
/// has errors at start or cannot be drawn with the options' evaluation (Tape: the model has no
/// tape, GpuRenderer::create_for), no window or GL context can be made, a frame or the last
/// screenshot fails, 2 the model file cannot be read at start. A reloaded model is drawn with
/// the same evaluation, or is reported as having errors.
int run_viewer(const ViewerSettings& settings);

} // namespace hf::viewer
