#pragma once
// `hfsketch bench [MODEL.hf ...] [options]`: the speed benchmark (README.md, "Benchmark"). For
// each model and style it times the GPU renderer's frames (one context, the programs compiled
// once), the shader compile, the whole `hfsketch render` command and the CPU reference, and
// compares them with the paper's marching at the smallest Lipschitz value whose hit mask agrees
// with the dense reference. Prints a table on standard output and writes the numbers as JSON.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hf::tool {

/// The command line of `hfsketch bench`, as typed (checked by run_bench).
struct BenchArguments {
    /// Model files; none: the four of the paper (sphere, chair, ant, tiger of models/).
    std::vector<std::string> models;
    /// Folder of the default models.
    std::string models_dir = "models";
    /// Every model of models_dir, its others/ and corpus/ folders instead of the four.
    bool corpus = false;
    std::string size = "600x600";
    std::string styles = "strokes,dither8";
    /// Timed frames per model and style, after `warmup` frames that are not timed.
    int runs = 5;
    int warmup = 1;
    /// Runs of the whole `hfsketch render` command per model and style.
    int command_runs = 1;
    /// Image size (square) of the dense reference and of the paper's Lipschitz search.
    int search_size = 120;
    std::string lipschitz = "1,2,5,10,20,50,100,200,500,1000";
    /// Smallest fraction of pixels whose hit/miss must agree with the dense reference.
    double agreement = 0.999;
    /// Seconds one render of the paper's marching may take; beyond, the search stops and the
    /// full-size frames are estimated from the search size.
    double time_cap = 20;
    /// Image size (square) of the CPU reference's renders (scaled to the full size).
    int cpu_size = 150;
    std::string json = "bench.json";
    std::string gl = "egl";
    /// --gl-device as typed: empty (not given), "list" or a device number; also passed to the
    /// timed `hfsketch render` commands.
    std::string gl_device;
};

/// Adds the `bench` subcommand with every option (and its --help text) to `app`, filling
/// `arguments` when it is parsed.
CLI::App* add_bench_command(CLI::App& app, BenchArguments& arguments);

/// Runs `hfsketch bench`. Prints "hfsketch bench: <why>" on standard error and returns 1 when
/// a model does not compile, no GL context can be made or a render fails, 2 for bad options;
/// 0 when the table and the JSON file were written (or, for `--gl-device list`, the devices
/// listed).
int run_bench(const BenchArguments& arguments);

} // namespace hf::tool
