#pragma once
// Helpers shared by the render tests: compiling models and the default options of a test.

#include <stdexcept>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::render::test {

/// Compiles a model file of models/ (CPU evaluator only); throws when it does not compile.
inline CompileResult compile_model(const std::string& name) {
    std::string error;
    std::optional<SourceFile> source =
        read_source_file(std::string(HFSKETCH_MODELS_DIR) + "/" + name, error);
    if (!source) {
        throw std::runtime_error(error);
    }
    CompileOptions options;
    options.emit_glsl = false;
    options.validate_glsl = false;
    CompileResult result = compile(*source, options);
    if (!result.ok) {
        throw std::runtime_error(name + " does not compile");
    }
    return result;
}

/// Compiles HyperFun source text (CPU evaluator only); throws when it does not compile.
inline CompileResult compile_text(const std::string& text) {
    CompileOptions options;
    options.emit_glsl = false;
    options.validate_glsl = false;
    CompileResult result = compile(SourceFile{"test.hf", text}, options);
    if (!result.ok) {
        throw std::runtime_error("test model does not compile");
    }
    return result;
}

/// Options for `model` at `size` x `size` in `style` with the paper's lines, its bbox comment
/// as the box.
inline RenderOptions options_for(const CompileResult& model, Style style, int size) {
    RenderOptions options;
    options.style = style;
    // The paper's lines and strokes unless a test asks for others.
    options.lines = Lines::Paper;
    options.stroke_direction = StrokeDirection::Paper;
    options.stroke_anchor = StrokeAnchor::Screen;
    options.width = size;
    options.height = size;
    if (model.info.bbox) {
        options.bbox = *model.info.bbox;
    }
    return options;
}

/// Where failing image comparisons write their PNGs.
inline std::string diff_root() { return HFSKETCH_RENDER_DIFF_DIR; }

} // namespace hf::render::test
