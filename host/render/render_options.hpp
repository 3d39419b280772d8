#pragma once
// Everything that decides what a render looks like: one documented struct (docs/rendering.md
// gives the meaning of every field; `hfsketch render --help` lists them as options).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/model_info.hpp"

namespace hf::render {

/// The paper's styles plus plain shading for looking at a model, and the colour styles of the
/// paper's future work (docs/rendering.md, "Colour styles").
enum class Style {
    Shaded,
    Silhouette,
    Dither8,
    Dither4,
    Random,
    Strokes,
    ColourPencil, ///< strokes in the colour of the surface, layered, over a paper grain
    Watercolour,  ///< washes of the surface's colour with wet edges and granulation
    Brush,        ///< wide tapered strokes placed like the pencil's, coloured like them
};

/// The style's --style name.
constexpr const char* style_name(Style style) {
    switch (style) {
    case Style::Shaded:
        return "shaded";
    case Style::Silhouette:
        return "silhouette";
    case Style::Dither8:
        return "dither8";
    case Style::Dither4:
        return "dither4";
    case Style::Random:
        return "random";
    case Style::Strokes:
        return "strokes";
    case Style::ColourPencil:
        return "colour-pencil";
    case Style::Watercolour:
        return "watercolour";
    case Style::Brush:
        return "brush";
    }
    return "unknown";
}

/// Whether the style's picture is in colour whatever the model (the colour styles).
constexpr bool is_colour_style(Style style) {
    return style == Style::ColourPencil || style == Style::Watercolour || style == Style::Brush;
}

/// Whether the style draws strokes per mega-pixel (the pencil's, the colour pencil's, the brush's).
constexpr bool draws_strokes(Style style) {
    return style == Style::Strokes || style == Style::ColourPencil || style == Style::Brush;
}

/// The grey style whose passes (marching, mega-pixels, strokes, lines) a style's picture is
/// made from: the colour styles are drawn over a grey picture, as colour models are.
constexpr Style grey_style(Style style) {
    switch (style) {
    case Style::ColourPencil:
    case Style::Brush:
        return Style::Strokes;
    case Style::Watercolour:
        return Style::Shaded;
    default:
        return style;
    }
}

/// How rays look for the surface (docs/rendering.md, "Marching").
enum class Marching {
    Interval,  ///< default: interval descent over the dense grid, started by the tile pass
    Lipschitz, ///< the paper's: step max(|f| / L, D / 4096)
    Dense,     ///< the reference: f at every grid point (D / 4096 apart), slow
};

/// How the model's field is evaluated (docs/tape.md).
enum class Evaluation {
    /// The back end's default: Glsl on the GPU; on the CPU Tape where the model has a tape,
    /// else Tree
    Automatic,
    Glsl, ///< GPU: the model transpiled to a GLSL function (hf2glsl), compiled per model
    /// GPU: the model lowered to a tape that one interpreter shader runs, pruned per tile; CPU:
    /// the tape's evaluators, the marching on tapes pruned per tile
    Tape,
    Tree, ///< CPU: the tree evaluator walks the checked program (hf::Evaluator)
};

/// How outlines are found (docs/rendering.md, "Lines").
enum class Lines {
    Paper,   ///< the paper's: a hit pixel is silhouette where |cos(n, v)| < threshold
    Contour, ///< contours and creases from neighbouring pixels, drawn line_width pixels wide
};

/// Which way the pencil strokes of a block run (docs/rendering.md, "Strokes").
enum class StrokeDirection {
    Paper, ///< the paper's s = v x grad f; (1, 0) where it vanishes (a face towards the viewer)
    Form,  ///< s, turned towards the hatch angle on screen where s is short (flat, facing)
};

/// What the strokes of a block are placed and seeded by (docs/rendering.md, "Strokes").
enum class StrokeAnchor {
    Screen,  ///< the paper's: the block centre, offsets hashed from the block (bx, by)
    Surface, ///< particles fixed in object space, owned by the block they land in on screen
};

enum class Backend { Gpu, Cpu };
enum class GlApi { Egl, Osmesa };

/// The headless GL context of the GPU back end.
struct GlChoice {
    // Not explicit: a GlApi alone is a choice (EGL's default order).
    GlChoice(GlApi gl_api = GlApi::Egl, std::optional<int> device = std::nullopt)
        : api(gl_api), egl_device(device) {}

    GlApi api;
    /// The EGL device to use alone (--gl-device N); none: a hardware device first, software
    /// only when nothing else works (host/context/egl_device_order.hpp).
    std::optional<int> egl_device;
};

struct RenderOptions {
    Style style = Style::Strokes;
    int width = 600;
    int height = 600;
    /// The box the camera frames and rays are clipped to (model comment, else 10).
    Bbox bbox{};
    /// Lines::Paper: silhouette when |cos(n, v)| < threshold.
    double threshold = 0.2;
    /// How outlines are found; Lines::Paper ignores line_width and crease_angle.
    Lines lines = Lines::Contour;
    /// Lines::Contour: width of contour and crease lines in pixels (1 to 16).
    double line_width = 2;
    /// Lines::Contour: a crease line where the normals of neighbouring pixels of one surface
    /// differ by more than this many degrees (0 to 180; 180 draws no creases).
    double crease_angle = 60;
    /// Point lights in the camera frame around the bbox centre (docs/rendering.md).
    std::array<double, 3> light{60, 60, 100};
    std::optional<std::array<double, 3>> sub_light = std::array<double, 3>{60, -60, 50};
    /// Random dithering range R.
    double variation = 10;
    std::uint32_t seed = 1;
    Marching marching = Marching::Interval;
    Evaluation evaluation = Evaluation::Automatic;
    double lipschitz = 1;
    /// Camera orbit around the bbox centre, degrees; 0,0 looks along -z.
    double azimuth = 0;
    double elevation = 0;
    /// Vertical field of view in degrees; nullopt is orthographic.
    std::optional<double> perspective_fov;
    /// Magnification (the viewer's wheel): the pixel size (orthographic) or tan(FOV / 2)
    /// (perspective) is divided by it. Must be positive; 1 frames the whole bbox.
    double zoom = 1;
    /// Offset of the image centre from the bbox centre along the view frame's right and up, in
    /// model units (the viewer's pan); 0,0 centres the bbox.
    std::array<double, 2> pan{0, 0};
    /// Stroke length in pixels (default: the mega-pixel width, 8).
    double stroke_length = 8;
    StrokeDirection stroke_direction = StrokeDirection::Form;
    /// StrokeDirection::Form: the screen angle of the hatching where the surface faces the
    /// viewer, degrees anticlockwise from the image's x axis (45: lower left to upper right).
    double hatch_angle = 45;
    StrokeAnchor stroke_anchor = StrokeAnchor::Surface;
    /// Two more strokes across the three of the darkest blocks (Table 1's 49-64 black points).
    bool crosshatch = false;
    /// The colour (R, G, B in 0..1) of a surface whose model has no attribute array s, in the
    /// colour styles (a model with s is drawn in the colours s gives).
    std::array<double, 3> colour{0.72, 0.36, 0.16};
    /// a[1], a[2], ... of the model.
    std::vector<double> params;
};

/// The options the grey passes run with: the style replaced by its grey style, and for the
/// colour pencil the cross strokes of its layered hatching.
inline RenderOptions grey_pass_options(const RenderOptions& options) {
    RenderOptions grey = options;
    grey.style = grey_style(options.style);
    grey.crosshatch = options.crosshatch || options.style == Style::ColourPencil;
    return grey;
}

} // namespace hf::render
