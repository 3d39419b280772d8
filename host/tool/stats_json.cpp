#include "host/tool/stats_json.hpp"

#include "host/tool/json_output.hpp"

namespace hf::tool {

std::string stats_json(const render::RenderStats& stats, const render::GlUsed& gl,
                       const std::string& backend, int tiles, double peak_rss_mib) {
    Json json = {{"backend", backend},
                 {"pixels", stats.pixels},
                 {"hits", stats.hits},
                 {"mean_steps", json_number(stats.mean_steps)},
                 {"max_steps", stats.max_steps},
                 {"field_evaluations", stats.field_evaluations},
                 {"interval_evaluations", stats.interval_evaluations},
                 {"cut_short", stats.cut_short},
                 {"pixel_draws", stats.pixel_draws},
                 {"tiles", tiles},
                 {"evaluation", stats.evaluation},
                 {"peak_rss_mib", json_number(peak_rss_mib, 1)}};
    if (stats.evaluation == "tape") {
        json["tape_instructions"] = stats.tape_instructions;
        json["tile_tape_instructions_mean"] =
            stats.tape_tiles > 0 ? json_number(static_cast<double>(stats.tile_tape_instructions) /
                                               static_cast<double>(stats.tape_tiles))
                                 : Json(nullptr);
    }
    Json ms = Json::object();
    for (const auto& [pass, pass_ms] : stats.pass_ms) {
        ms[pass] = json_number(pass_ms);
    }
    json["ms"] = ms;
    json["gl"] = gl.backend.empty() ? Json(nullptr)
                                    : Json{{"backend", gl.backend},
                                           {"vendor", gl.vendor},
                                           {"renderer", gl.renderer},
                                           {"version", gl.version}};
    return json.dump();
}

} // namespace hf::tool
