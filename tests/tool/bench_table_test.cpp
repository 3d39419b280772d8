// The table and the targets `hfsketch bench` prints, from rows with round numbers.

#include <string>

#include <gtest/gtest.h>

#include "host/tool/bench/bench_table.hpp"
#include "tests/tool/bench_row_example.hpp"

namespace hf::tool {
namespace {

std::string line_of(const std::string& text, std::size_t index) {
    std::size_t begin = 0;
    for (std::size_t k = 0; k < index; ++k) {
        begin = text.find('\n', begin) + 1;
    }
    return text.substr(begin, text.find('\n', begin) - begin);
}

TEST(BenchTable, HasAHeaderAndARowPerModelAndStyle) {
    const std::string text = bench::table({test::model_row(true)}, BenchArguments{});
    EXPECT_EQ(line_of(text, 0),
              "| model | style | GPU frame ms | of it marching | points/px | intervals/px | "
              "compile ms | command ms cold / warm | CPU ref ms | paper L | paper frame ms | "
              "evals/px paper / ours | evals ratio | x paper | x CPU |");
    EXPECT_EQ(line_of(text, 1),
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    EXPECT_EQ(line_of(text, 2), "| sphere | strokes | 20.0 | 12.0 | 9.6 | 4.3 | 900 | 1800 / 700 "
                                "| 400 tape | 10 | 60 | 30.0 / 15.0 | 2.0 | 3.0 | 20.0 |");
    EXPECT_EQ(line_of(text, 3), "");
    EXPECT_EQ(line_of(text, 4).rfind("GPU frame: median of 5 frames after 1 warm-up", 0), 0u);
}

TEST(BenchTable, MarksAnEstimateAndWhatWasNotFound) {
    bench::ModelRow estimated = test::model_row(true);
    estimated.styles[0].paper_measured = false;
    bench::ModelRow capped = test::model_row(false);
    capped.search_capped = true;
    const std::string text = bench::table({estimated, capped}, BenchArguments{});
    EXPECT_EQ(line_of(text, 2), "| sphere | strokes | 20.0 | 12.0 | 9.6 | 4.3 | 900 | 1800 / 700 "
                                "| 400 tape | 10 | 60 (est.) | 30.0 / 15.0 | 2.0 | 3.0 | 20.0 |");
    EXPECT_EQ(line_of(text, 3), "| sphere | strokes | 20.0 | 12.0 | 9.6 | 4.3 | 900 | 1800 / 700 "
                                "| 400 tape | capped | - | - | - | - | 20.0 |");
}

TEST(BenchTable, TargetsSayMetOrMissedByHowMuch) {
    bench::ModelRow tiger = test::model_row(false);
    tiger.name = "tiger";
    EXPECT_EQ(bench::targets({test::model_row(true), tiger}),
              "- sphere evals ratio vs the paper: 2.0 (target >= 10): missed by a factor 5.0\n"
              "- sphere strokes frame ms: 20.0 (target <= 15): missed by a factor 1.3\n"
              "- tiger evals ratio vs the paper: no Lipschitz value of the list matched (none)\n"
              "- tiger strokes frame ms: 20.0 (target <= 250): met\n"
              "- tiger strokes command ms (shader cache off): 1800.0 (target <= 1500): missed by "
              "a factor 1.2\n"
              "- tiger strokes command ms (shader cache warm): 700.0 (target <= 1500): met\n");
}

} // namespace
} // namespace hf::tool
