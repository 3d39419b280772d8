// GpuRenderer::create_from_tape: the renderer on the tape interpreter (docs/tape.md), apart from
// gpu_renderer.cpp, which only binds the tape's buffer.

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/glsl_emitter.hpp"
#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/interpreter_glsl.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "host/gl/tape_buffer.hpp"
#include "host/render/camera.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/render/stopwatch.hpp"
#include "host/render/tile_tapes.hpp"
#include "host/render/uniforms.hpp"

namespace hf::render {

namespace {

/// Side of a per-tile tape's tile in pixels, and coarse tiles per side of 4 of them.
constexpr int k_tape_tile_size = 16;

/// The boxes a tile tape is simplified over reach beyond its rays by this fraction of the bbox
/// diagonal: more than the marching's own pad (D / 2^20) and the interval form's widening.
constexpr double k_tape_tile_pad = 0x1p-16;

/// The words of `whole` followed by each tile tape's instructions, and per tile its table
/// entry. A tile tape that does not fit the interpreter's registers runs the whole tape.
struct PackedTileTapes {
    std::vector<std::uint32_t> words;
    std::vector<std::uint32_t> table;
};

PackedTileTapes pack_tile_tapes(const tape::GpuTape& whole, const TileTapes& tiles) {
    PackedTileTapes packed;
    packed.words = whole.words;
    std::vector<tape::GpuTapeEntry> entries(tiles.tapes.size(), tape::whole_tape_entry(whole));
    for (std::size_t t = 1; t < tiles.tapes.size(); ++t) {
        std::string unused;
        if (const std::optional<tape::GpuTapeEntry> entry =
                tape::append_tape_code(tiles.tapes[t], packed.words, unused)) {
            entries[t] = *entry;
        }
    }
    packed.table.reserve(4 * tiles.tape_of_tile.size());
    for (const std::uint32_t index : tiles.tape_of_tile) {
        entries[index].append_to(packed.table);
    }
    return packed;
}

} // namespace

std::optional<GpuRenderer> GpuRenderer::create_for(const host::GlFunctions& gl,
                                                   const CompileResult& model,
                                                   const RenderOptions& options,
                                                   std::string& error) {
    if (options.evaluation != Evaluation::Tape || !model.ok || !model.program) {
        return create(gl, model, error);
    }
    tape::LowerResult lowered = tape::lower(*model.program, options.params);
    std::string why;
    if (lowered.tape) {
        std::optional<GpuRenderer> renderer = create_from_tape(gl, model, *lowered.tape, why);
        if (renderer) {
            renderer->tape_program_ = model.program;
            renderer->tape_params_ = options.params;
            return renderer;
        }
    } else {
        why = lowered.reason;
    }
    error = "the model cannot be evaluated as a tape: " + why;
    return std::nullopt;
}

bool GpuRenderer::prepare_tape(const RenderOptions& options, const ImageRegion& window,
                               std::string& error) {
    if (!tape_) {
        return true;
    }
    const Clock::time_point start = Clock::now();
    if (tape_program_ && options.params != tape_params_) {
        tape::LowerResult lowered = tape::lower(*tape_program_, options.params);
        if (!lowered.tape) {
            error =
                "the model cannot be evaluated as a tape with these parameters: " + lowered.reason;
            return false;
        }
        tape_ = std::move(lowered.tape);
        tape_params_ = options.params;
        gpu_tape_.reset();
    }
    if (!gpu_tape_) {
        gpu_tape_ = tape::encode_for_gpu(*tape_, error);
        if (!gpu_tape_) {
            return false;
        }
        // The interpreter has no case for an op group it was not compiled with: refused
        // rather than drawn with those operations' values left 0.
        if ((gpu_tape_->op_groups & ~interpreter_op_groups_) != 0) {
            error = "the model's tape with these parameters needs operations that the tape "
                    "interpreter was not built with: render with these parameters from the start";
            gpu_tape_.reset();
            return false;
        }
    }
    const Uniforms uniforms(*gl_, programs_.trace.id());
    PackedTileTapes packed;
    const std::vector<std::uint32_t>* words = &gpu_tape_->words;
    if (options.marching == Marching::Lipschitz) {
        // The Lipschitz stepping reads the field's value, which only the whole tape has.
        tape::whole_tape_entry(*gpu_tape_).append_to(packed.table);
        uniforms.set("u_tape_tile_size", 0);
        tile_tape_instructions_ = 0;
        tape_tiles_ = 0;
    } else {
        const Camera camera(options);
        TileTapeSettings settings;
        settings.tile_size = k_tape_tile_size;
        settings.pad = camera.diagonal_ * k_tape_tile_pad;
        settings.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        const TileTapes tiles = build_tile_tapes(*tape_, camera, window, settings);
        packed = pack_tile_tapes(*gpu_tape_, tiles);
        words = &packed.words;
        uniforms.set("u_tape_tile_size", tiles.tile_size);
        uniforms.set("u_tape_tiles_x", tiles.tiles_x);
        uniforms.set("u_tape_tiles_y", tiles.tiles_y);
        tile_tape_instructions_ = tiles.instructions_over_tiles();
        tape_tiles_ = static_cast<long long>(tiles.tape_of_tile.size());
    }
    tape_buffer_ = host::create_tape_buffer(*gl_, *words);
    tape_tiles_buffer_ = host::create_tape_buffer(*gl_, packed.table);
    host::bind_tape_buffer(*gl_, tape_buffer_);
    host::bind_tape_tiles_buffer(*gl_, tape_tiles_buffer_);
    pass_ms_.emplace_back("tapes", milliseconds_since(start));
    return true;
}

std::optional<GpuRenderer> GpuRenderer::create_from_tape(const host::GlFunctions& gl,
                                                         const CompileResult& model,
                                                         const tape::Tape& tape,
                                                         std::string& error) {
    if (!model.ok || !model.program) {
        error = "the GPU renderer needs a model that compiled";
        return std::nullopt;
    }
    std::optional<tape::GpuTape> words = tape::encode_for_gpu(tape, error);
    if (!words) {
        return std::nullopt;
    }
    const CheckedProgram& program = *model.program;
    const Object& main = program.program.objects[static_cast<std::size_t>(program.main_object)];
    tape::InterpreterOptions options;
    options.op_groups = words->op_groups;
    options.tile_tapes = true;
    CompileResult interpreted = model;
    try {
        interpreted.glsl = tape::interpreter_glsl(main.has_s ? main.s_length : 0, options);
    } catch (const std::runtime_error& e) {
        error = std::string("the renderer's shaders are missing: ") + e.what();
        return std::nullopt;
    }
    // No line of the interpreter comes from the model.
    interpreted.glsl_line_offsets.assign(
        static_cast<std::size_t>(
            std::count(interpreted.glsl.begin(), interpreted.glsl.end(), '\n')),
        k_no_source_offset);
    std::optional<GpuRenderer> renderer = create(gl, interpreted, error);
    if (renderer) {
        renderer->tape_ = tape;
        renderer->interpreter_op_groups_ = options.op_groups;
        renderer->gpu_tape_ = std::move(words);
    }
    return renderer;
}

} // namespace hf::render
