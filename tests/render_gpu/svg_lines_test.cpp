// --svg is the drawing for a pen plotter, so it must hold every line of the PNG (issue 14): the
// SVG of `render MODEL --view 30,20 --style silhouette` is rasterised with librsvg
// (rsvg-convert) and compared with the PNG's line ink, on the chair (slats and rails: inner
// contours and creases) and the cube (its creases).
//
// Measures, over the pixels the PNG inks black (the lines): the share the rasterised SVG also
// inks (darker than grey 128), at least k_min_coverage; and the pixels the SVG inks where the
// PNG has no ink, at most k_max_spill of the PNG's ink. The paths are drawn at the ink's width
// with round caps, so their edges fall on pixel edges where a line runs along the pixel grid
// and cut pixels in two where it runs at a slant: a slanted line's edge pixels land on either
// side of grey 128, which costs coverage and adds spill alike (a few percent each on these
// models, see the printed measures); a line left out costs its whole length.

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "host/render/png_io.hpp"
#include "host/render/renderer.hpp"
#include "host/render/svg.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

constexpr double k_min_coverage = 0.95;
constexpr double k_max_spill = 0.10;
constexpr int k_size = 400;

struct InkMatch {
    long long png_ink = 0;
    long long covered = 0;
    long long spill = 0;
};

/// Writes `svg` to HFSKETCH_RENDER_DIFF_DIR/svg_<name>/drawing.svg and rasterises it with
/// rsvg-convert on white into drawing.png beside it; the raster read back as grey (read_png),
/// nullopt when either fails (the test has failed then).
std::optional<GreyImage> rasterise(const std::string& svg, const std::string& name) {
    const std::filesystem::path folder =
        std::filesystem::path(HFSKETCH_RENDER_DIFF_DIR) / ("svg_" + name);
    std::filesystem::create_directories(folder);
    const std::filesystem::path svg_path = folder / "drawing.svg";
    const std::filesystem::path raster = folder / "drawing.png";
    std::ofstream(svg_path) << svg;
    const std::string command =
        "rsvg-convert -b white -f png -o '" + raster.string() + "' '" + svg_path.string() + "'";
    if (std::system(command.c_str()) != 0) {
        ADD_FAILURE() << command << " failed (Debian: librsvg2-bin)";
        return std::nullopt;
    }
    std::string error;
    std::optional<GreyImage> drawn = read_png(raster.string(), error);
    if (!drawn) {
        ADD_FAILURE() << error;
    }
    return drawn;
}

void expect_svg_holds_the_lines(const std::string& name) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model(name, error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Silhouette, k_size);
    options.lines = Lines::Contour; // the command's default
    options.azimuth = 30;
    options.elevation = 20;
    const std::optional<RenderResult> result =
        render_model(*model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(result) << error;

    const std::optional<GreyImage> drawn = rasterise(render_svg(*result), name);
    ASSERT_TRUE(drawn);
    ASSERT_EQ(drawn->width, options.width);
    ASSERT_EQ(drawn->height, options.height);

    InkMatch match;
    for (std::size_t k = 0; k < drawn->pixels.size(); ++k) {
        const bool png_ink = result->image.pixels[k] < 128;
        const bool svg_ink = drawn->pixels[k] < 128;
        match.png_ink += png_ink ? 1 : 0;
        match.covered += png_ink && svg_ink ? 1 : 0;
        match.spill += !png_ink && svg_ink ? 1 : 0;
    }
    ASSERT_GT(match.png_ink, 0) << "the PNG has no lines";
    const double coverage = static_cast<double>(match.covered) / static_cast<double>(match.png_ink);
    const double spill = static_cast<double>(match.spill) / static_cast<double>(match.png_ink);
    std::cout << name << ": PNG ink " << match.png_ink << " pixels, covered by the SVG "
              << coverage * 100 << "%, SVG ink where the PNG has none " << spill * 100
              << "% of it\n";
    EXPECT_GE(coverage, k_min_coverage) << "the SVG lacks lines of the PNG (svg_" << name << ")";
    EXPECT_LE(spill, k_max_spill) << "the SVG inks where the PNG has no lines (svg_" << name << ")";
}

TEST(SvgLines, Chair) { expect_svg_holds_the_lines("chair"); }

TEST(SvgLines, Cube) { expect_svg_holds_the_lines("cube"); }

// Style::Watercolour: a plotter cannot draw washes, so the SVG embeds the colour picture as a PNG
// <image> under the pen paths; rasterised, it is the PNG (compared in stb's grey, that read_png
// gives: (77 R + 150 G + 29 B) >> 8, within 2 levels), and the same render's SVG without the
// picture (the grey styles' document) has no <image>.
TEST(SvgLines, WatercolourEmbedsThePicture) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("sphere", error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Watercolour, 96);
    options.height = 80;
    const std::optional<RenderResult> result =
        render_model(*model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(result) << error;
    EXPECT_EQ(render_svg(*result).find("<image"), std::string::npos);

    const std::optional<GreyImage> drawn = rasterise(render_svg(*result, true), "watercolour");
    ASSERT_TRUE(drawn);
    ASSERT_EQ(drawn->width, options.width);
    ASSERT_EQ(drawn->height, options.height);
    long long off = 0;
    for (std::size_t k = 0; k < drawn->pixels.size(); ++k) {
        const std::uint8_t* rgb = result->colour.data() + 3 * k;
        const int grey = (77 * rgb[0] + 150 * rgb[1] + 29 * rgb[2]) >> 8;
        off += std::abs(grey - int(drawn->pixels[k])) > 2 ? 1 : 0;
    }
    EXPECT_EQ(off, 0) << "pixels of the rasterised SVG unlike the picture (svg_watercolour)";
}

} // namespace
} // namespace hf::render::test
