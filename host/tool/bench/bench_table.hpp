#pragma once
// The text `hfsketch bench` prints: the table (GitHub markdown) and the targets of issue 5.

#include <string>
#include <vector>

#include "host/tool/bench/bench_rows.hpp"
#include "host/tool/bench_command.hpp"

namespace hf::tool::bench {

/// `value` with `digits` decimals ("null" when it is not finite).
std::string number(double value, int digits = 3);

/// The paper's L of `row` ("capped" when the search hit --time-cap, "none" when no value of
/// the list matched).
std::string lipschitz_text(const ModelRow& row);

/// The table (GitHub markdown) of every model and style, with the paragraph that explains its
/// columns.
std::string table(const std::vector<ModelRow>& rows, const BenchArguments& arguments);

/// Each target of issue 5 that the rows measure, met or missed and by how much, a line each.
std::string targets(const std::vector<ModelRow>& rows);

} // namespace hf::tool::bench
