// The JSON of `hfsketch render --stats` and `hfsketch bench --json` parses back with the
// members in their documented order, text escaped and unknown numbers null.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/tool/bench/bench_json.hpp"
#include "host/tool/json_output.hpp"
#include "host/tool/stats_json.hpp"
#include "tests/tool/bench_row_example.hpp"

namespace hf::tool {
namespace {

std::vector<std::string> keys(const Json& object) {
    std::vector<std::string> names;
    for (const auto& [key, value] : object.items()) {
        names.push_back(key);
    }
    return names;
}

render::RenderResult gpu_result() {
    render::RenderResult result;
    result.stats.pixels = 4800;
    result.stats.hits = 1200;
    result.stats.mean_steps = 7.123456;
    result.stats.max_steps = 31;
    result.stats.field_evaluations = 12345678901LL;
    result.stats.interval_evaluations = 42;
    result.stats.pass_ms = {{"tiles", 1.23456}, {"pixels", 0.0004}, {"readback", 12.0}};
    result.gl = {"EGL, surfaceless platform", "Mesa \"X.org\"", "llvmpipe\t(LLVM)\n", "4.5", ""};
    return result;
}

TEST(StatsJson, IsOneLineWithTheCountersInOrder) {
    const std::string text = stats_json(gpu_result().stats, gpu_result().gl, "gpu", 4, 123.456);
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
    const Json json = Json::parse(text);
    EXPECT_EQ(keys(json), (std::vector<std::string>{
                              "backend", "pixels", "hits", "mean_steps", "max_steps",
                              "field_evaluations", "interval_evaluations", "cut_short",
                              "pixel_draws", "tiles", "evaluation", "peak_rss_mib", "ms", "gl"}));
    EXPECT_EQ(json["backend"], "gpu");
    EXPECT_EQ(json["pixels"], 4800);
    EXPECT_EQ(json["field_evaluations"], 12345678901LL);
    EXPECT_EQ(json["mean_steps"], 7.123);
    EXPECT_EQ(json["tiles"], 4);
    EXPECT_EQ(json["peak_rss_mib"], 123.5);
    EXPECT_EQ(keys(json["ms"]), (std::vector<std::string>{"tiles", "pixels", "readback"}));
    EXPECT_EQ(json["ms"]["tiles"], 1.235);
    EXPECT_EQ(json["ms"]["pixels"], 0.0);
    EXPECT_EQ(keys(json["gl"]),
              (std::vector<std::string>{"backend", "vendor", "renderer", "version"}));
    EXPECT_EQ(json["gl"]["vendor"], "Mesa \"X.org\"");
    EXPECT_EQ(json["gl"]["renderer"], "llvmpipe\t(LLVM)\n");
}

TEST(StatsJson, GlIsNullOnTheCpu) {
    EXPECT_TRUE(Json::parse(stats_json(gpu_result().stats, {}, "cpu", 1, 1.0))["gl"].is_null());
}

TEST(JsonNumber, RoundsAndWritesNullForWhatIsNotFinite) {
    EXPECT_EQ(json_number(2.0 / 3.0).dump(), "0.667");
    EXPECT_EQ(json_number(0.123456, 5).dump(), "0.12346");
    EXPECT_EQ(json_number(1234.5, 0).dump(), "1235.0");
    EXPECT_TRUE(json_number(NAN).is_null());
    EXPECT_TRUE(json_number(INFINITY).is_null());
}

TEST(BenchJson, ModelHasItsMembersInOrder) {
    const Json json = Json::parse(bench::model_json(test::model_row(true)).dump());
    EXPECT_EQ(keys(json), (std::vector<std::string>{
                              "model", "path", "link_ms", "first_frame_ms", "compile_ms",
                              "dense_reference", "default_marching_at_search_size",
                              "lipschitz_search", "paper_lipschitz", "search_capped", "styles"}));
    EXPECT_EQ(json["paper_lipschitz"], 10.0);
    EXPECT_EQ(json["lipschitz_search"][0]["on_cpu"], false);
    const Json& style = json["styles"][0];
    EXPECT_EQ(keys(style),
              (std::vector<std::string>{"style", "frame_ms_median", "frame_ms_min", "frame_ms",
                                        "pass_ms_median", "counts", "command_cold_ms_median",
                                        "command_cold_ms", "command_warm_ms_median",
                                        "command_warm_ms", "cpu_reference", "paper", "ratios"}));
    EXPECT_EQ(style["frame_ms"], Json::parse("[19.5, 20.0, 21.0]"));
    EXPECT_EQ(keys(style["pass_ms_median"]),
              (std::vector<std::string>{"tiles", "pixels", "strokes"}));
    EXPECT_EQ(style["paper"]["frame_measured"], true);
    EXPECT_EQ(style["cpu_reference"]["evaluation"], "tape");
    EXPECT_EQ(style["ratios"]["paper_evaluations_over_ours_at_search_size"], 2.0);
    EXPECT_EQ(style["ratios"]["paper_frame_over_ours"], 3.0);
    EXPECT_EQ(style["ratios"]["cpu_over_gpu"], 20.0);
    EXPECT_EQ(style["ratios"]["compile_over_command_cold"], 0.5);
}

TEST(BenchJson, WithoutThePapersLipschitzItsNumbersAreNull) {
    const Json json = Json::parse(bench::model_json(test::model_row(false)).dump());
    EXPECT_TRUE(json["paper_lipschitz"].is_null());
    const Json& style = json["styles"][0];
    EXPECT_TRUE(style["paper"].is_null());
    EXPECT_TRUE(style["ratios"]["paper_evaluations_over_ours_at_search_size"].is_null());
    EXPECT_TRUE(style["ratios"]["paper_frame_over_ours"].is_null());
    EXPECT_EQ(style["ratios"]["cpu_over_gpu"], 20.0);
}

TEST(BenchJson, DocumentHasTheSettingsAndEveryModel) {
    BenchArguments arguments;
    arguments.styles = "strokes";
    const Json machine = {{"cpu", "test \"cpu\""}};
    const Json json =
        Json::parse(bench::bench_json("2026-01-01T00:00:00Z", "2026-01-01T00:01:00Z", machine,
                                      arguments, {test::model_row(true), test::model_row(false)})
                        .dump());
    EXPECT_EQ(keys(json),
              (std::vector<std::string>{"started", "finished", "machine", "settings", "models"}));
    EXPECT_EQ(json["machine"]["cpu"], "test \"cpu\"");
    EXPECT_EQ(
        keys(json["settings"]),
        (std::vector<std::string>{"size", "styles", "runs", "warmup", "command_runs", "search_size",
                                  "lipschitz", "agreement", "time_cap_s", "cpu_size"}));
    EXPECT_EQ(json["settings"]["runs"], 5);
    EXPECT_EQ(json["settings"]["agreement"], 0.999);
    EXPECT_EQ(json["models"].size(), 2u);
}

} // namespace
} // namespace hf::tool
