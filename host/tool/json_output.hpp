#pragma once
// What the commands' machine-readable output (--stats, bench.json) is written with: nlohmann's
// JSON (Debian's nlohmann-json3-dev), members in the order they are set.

#include <nlohmann/json.hpp>

namespace hf::tool {

/// A JSON value whose objects keep their members in the order they were added.
using Json = nlohmann::ordered_json;

/// `value` rounded to `digits` decimals (a timing to the microsecond, a ratio to what it
/// means), as a JSON number; null when it is NaN or infinite.
Json json_number(double value, int digits = 3);

} // namespace hf::tool
