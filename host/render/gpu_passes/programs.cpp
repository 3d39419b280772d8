#include "host/render/gpu_passes/programs.hpp"

#include <stdexcept>
#include <string_view>

#include "hf2glsl/glsl_sources.hpp"
#include "host/gl/shader_program.hpp"
#include "host/render/colour.hpp"
#include "host/render/driver_log.hpp"

namespace hf::render::gpu_passes {

namespace {

// The shader files of each program, in the order they are concatenated after "#version 450"
// (and, for the trace pass, the model). Each file needs the ones before it.
constexpr std::string_view k_trace_files[] = {
    "render/hash.glsl",      "render/bayer.glsl",        "render/camera.glsl",
    "render/lighting.glsl",  "render/stroke_rules.glsl", "render/marching.glsl",
    "render/shading.glsl",   "render/megapixels.glsl",   "render/styles.glsl",
    "render/particles.glsl", "render/trace.frag"};
constexpr std::string_view k_stroke_vertex_files[] = {
    "render/hash.glsl",       "render/stroke_rules.glsl",   "render/shading.glsl",
    "render/megapixels.glsl", "render/strokes.glsl",        "render/pencil_colour.glsl",
    "render/brush.glsl",      "render/colour_strokes.glsl", "render/stroke.vert"};
constexpr std::string_view k_stroke_fragment_files[] = {
    "render/hash.glsl", "render/stroke_rules.glsl", "render/stroke.frag"};
constexpr std::string_view k_colour_stroke_fragment_files[] = {
    "render/hash.glsl", "render/stroke_rules.glsl", "render/pencil_colour.glsl",
    "render/brush.glsl", "render/colour_stroke.frag"};
constexpr std::string_view k_lines_files[] = {"render/camera.glsl", "render/edges.glsl",
                                              "render/lines.frag"};
constexpr std::string_view k_composite_files[] = {"render/hash.glsl",         "render/bayer.glsl",
                                                  "render/stroke_rules.glsl", "render/shading.glsl",
                                                  "render/megapixels.glsl",   "render/styles.glsl",
                                                  "render/composite.frag"};
constexpr std::string_view k_surface_colour_files[] = {"render/camera.glsl",
                                                       "render/surface_colour.frag"};
constexpr std::string_view k_colour_files[] = {
    "render/hash.glsl",          "render/camera.glsl",         "render/stroke_rules.glsl",
    "render/pencil_colour.glsl", "render/colour_strokes.glsl", "render/watercolour.glsl",
    "render/colour.frag"};

/// One stage's text: "#version 450", then each part after a "#line 1 <k>" so that the driver's
/// info log numbers lines within each file and names the file by its source string number.
class StageText {
  public:
    /// Adds `text` as source string `names_.size()`, reported as `name`.
    void add(std::string name, std::string text) {
        texts_.push_back("#line 1 " + std::to_string(names_.size()) + "\n");
        texts_.push_back(std::move(text));
        texts_.push_back("\n");
        names_.push_back(std::move(name));
    }

    /// Adds every shader file of `files` (glsl_source; throws std::runtime_error when missing).
    template <std::size_t N> void add_files(const std::string_view (&files)[N]) {
        for (std::string_view file : files) {
            add(std::string(file), glsl_source(file));
        }
    }

    /// A stage that is one file with its own #version line, taken as it is.
    static StageText whole(std::string name, std::string text) {
        StageText stage;
        stage.versioned_ = false;
        stage.texts_.push_back(std::move(text));
        stage.names_.push_back(std::move(name));
        return stage;
    }

    /// The stage of `type` made of this text (its parts point into this object).
    host::ShaderStage stage(GLenum type) const {
        host::ShaderStage result{type, {}};
        if (versioned_) {
            result.parts.push_back(k_version);
        }
        result.parts.insert(result.parts.end(), texts_.begin(), texts_.end());
        return result;
    }

    /// "source strings: 0 the model, 1 render/hash.glsl, ...", to go with an info log.
    std::string legend() const {
        std::string text = "source strings:";
        for (std::size_t k = 0; k < names_.size(); ++k) {
            text += (k == 0 ? " " : ", ") + std::to_string(k) + " " + names_[k];
        }
        return text;
    }

  private:
    static constexpr std::string_view k_version = "#version 450\n";
    bool versioned_ = true;
    std::vector<std::string> texts_;
    std::vector<std::string> names_;
};

/// The text of every stage of every program, before any is compiled.
struct ProgramTexts {
    StageText fullscreen;
    StageText trace;
    StageText stroke_vertex;
    StageText colour_stroke_vertex;
    StageText stroke_fragment;
    StageText colour_stroke_fragment;
    StageText line_stages[k_line_stages];
    StageText composite;
    StageText surface_colour;
    StageText colour;
};

/// The texts of `model`'s programs (throws std::runtime_error when a shader file is missing).
ProgramTexts program_texts(const CompileResult& model, bool has_colour) {
    ProgramTexts texts;
    texts.fullscreen =
        StageText::whole("render/fullscreen.vert", glsl_source("render/fullscreen.vert"));
    texts.trace.add("the model", model.glsl);
    texts.trace.add_files(k_trace_files);
    // stroke.vert's k_colour_strokes: the grey and the colour stroke pass are a program each.
    texts.stroke_vertex.add("the stroke pass", "const bool k_colour_strokes = false;\n");
    texts.stroke_vertex.add_files(k_stroke_vertex_files);
    texts.colour_stroke_vertex.add("the stroke pass", "const bool k_colour_strokes = true;\n");
    texts.colour_stroke_vertex.add_files(k_stroke_vertex_files);
    texts.stroke_fragment.add_files(k_stroke_fragment_files);
    texts.colour_stroke_fragment.add_files(k_colour_stroke_fragment_files);
    for (int stage = 0; stage < k_line_stages; ++stage) {
        texts.line_stages[stage].add("the line stage",
                                     "const int k_stage = " + std::to_string(stage) + ";\n");
        texts.line_stages[stage].add_files(k_lines_files);
    }
    texts.composite.add_files(k_composite_files);
    // A model without s is drawn in colour only in the colour styles, in u_colour.
    texts.surface_colour.add(has_colour ? "the model" : "the uniform colour",
                             has_colour ? model.glsl : std::string("#define HF_UNIFORM_COLOUR\n"));
    texts.surface_colour.add_files(k_surface_colour_files);
    texts.colour.add_files(k_colour_files);
    return texts;
}

/// Builds a program of a vertex and a fragment stage into `program`; on failure returns false and
/// `error` ends with the legend of the stage that failed. When `model` is given, source string 0
/// of the fragment stage is its GLSL: the driver's errors about it come first, as diagnostics at
/// the model's statements.
bool build(const host::GlFunctions& gl, const StageText& vertex, const StageText& fragment,
           const char* what, const CompileResult* model, host::GlProgram& program,
           std::string& error) {
    const host::ShaderStage stages[] = {vertex.stage(GL_VERTEX_SHADER),
                                        fragment.stage(GL_FRAGMENT_SHADER)};
    std::optional<host::GlProgram> built = host::build_program(gl, stages, error);
    if (!built) {
        const bool vertex_failed = error.rfind("vertex", 0) == 0;
        const std::string at_model =
            model != nullptr && !vertex_failed ? map_driver_log(error, 0, *model) : "";
        error = std::string("the ") + what + " shaders did not build: " + error + "(" +
                (vertex_failed ? vertex : fragment).legend() + ")";
        if (!at_model.empty()) {
            error = "the GL driver rejected the GLSL made from the model:\n" + at_model + error;
        }
        return false;
    }
    program = std::move(*built);
    return true;
}

} // namespace

std::optional<GpuPrograms> build_programs(const host::GlFunctions& gl, const CompileResult& model,
                                          std::string& error) {
    GpuPrograms programs;
    programs.model_has_colour = model_has_colour(model);
    programs.param_count = model.info.param_count;
    const bool has_colour = programs.model_has_colour;
    ProgramTexts texts;
    try {
        texts = program_texts(model, has_colour);
    } catch (const std::runtime_error& e) {
        error = std::string("the renderer's shaders are missing: ") + e.what();
        return std::nullopt;
    }
    const StageText& fullscreen = texts.fullscreen;
    if (!build(gl, fullscreen, texts.trace, "ray tracing", &model, programs.trace, error) ||
        !build(gl, texts.stroke_vertex, texts.stroke_fragment, "stroke", nullptr, programs.strokes,
               error)) {
        return std::nullopt;
    }
    programs.line_stages.resize(k_line_stages);
    for (int stage = 0; stage < k_line_stages; ++stage) {
        if (!build(gl, fullscreen, texts.line_stages[stage], "line", nullptr,
                   programs.line_stages[static_cast<std::size_t>(stage)], error)) {
            return std::nullopt;
        }
    }
    if (!build(gl, fullscreen, texts.composite, "composite", nullptr, programs.composite, error) ||
        !build(gl, fullscreen, texts.surface_colour, "surface colour",
               has_colour ? &model : nullptr, programs.surface_colour, error) ||
        !build(gl, fullscreen, texts.colour, "colour", nullptr, programs.colour, error) ||
        !build(gl, texts.colour_stroke_vertex, texts.colour_stroke_fragment, "colour stroke",
               nullptr, programs.colour_strokes, error)) {
        return std::nullopt;
    }
    GLuint vertex_array = 0;
    gl.glCreateVertexArrays(1, &vertex_array);
    programs.vertex_array = host::GlVertexArray(gl, vertex_array);
    return programs;
}

} // namespace hf::render::gpu_passes
