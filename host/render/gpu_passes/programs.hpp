#pragma once
// The GPU renderer's GL programs, one per pass (glsl/render/), built for one model.

#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "host/gl/gl_object.hpp"

namespace hf::render::gpu_passes {

// lines.frag's k_stage values (one program each, GpuPrograms::line_stages).
inline constexpr int k_line_stage_flags = 0;
inline constexpr int k_line_stage_mask = 1;
inline constexpr int k_line_stage_flag_tiles = 2;
inline constexpr int k_line_stages = 3;

/// Every program of a frame, and the vertex array their draws use. Belongs to the context that
/// was current when it was built.
struct GpuPrograms {
    /// The tile, mega-pixel and pixel passes (trace.frag, u_pass), with the model.
    host::GlProgram trace;
    /// The stroke pass (stroke.vert, stroke.frag).
    host::GlProgram strokes;
    /// The line pass (lines.frag), one program per stage, indexed by its k_stage.
    std::vector<host::GlProgram> line_stages;
    host::GlProgram composite;
    /// The surface colour pass (surface_colour.frag): with the model for a model with s, else
    /// in u_colour; and the colour pass (colour.frag).
    host::GlProgram surface_colour;
    host::GlProgram colour;
    /// The colour stroke pass of colour-pencil and brush (stroke.vert, colour_stroke.frag).
    host::GlProgram colour_strokes;
    host::GlVertexArray vertex_array;
    /// Whether the model's object has s (surface_colour is made with the model).
    bool model_has_colour = false;
    /// Length of the model's u_a array.
    int param_count = 0;
};

/// Compiles and links every program for `model` (a successful compile) with the functions of
/// the current context. Returns nullopt and sets `error` (with the driver's info log and the
/// legend of the stage's source strings) when a shader does not compile or link, or a shader
/// file is missing; when the driver rejects lines made from the model, `error` starts with
/// them as diagnostics at the model (file:line:col: error: ...).
std::optional<GpuPrograms> build_programs(const host::GlFunctions& gl, const CompileResult& model,
                                          std::string& error);

} // namespace hf::render::gpu_passes
