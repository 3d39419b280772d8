#include "host/tool/bench/model_list.hpp"

#include <filesystem>

namespace hf::tool::bench {

namespace {

/// The paper's test models, in models/.
constexpr const char* k_default_models[] = {"sphere.hf", "chair.hf", "ant.hf", "tiger.hf"};

} // namespace

std::vector<std::string> model_list(const BenchArguments& arguments) {
    if (!arguments.models.empty()) {
        return arguments.models;
    }
    std::vector<std::string> models;
    for (const char* name : k_default_models) {
        models.push_back((std::filesystem::path(arguments.models_dir) / name).string());
    }
    return models;
}

} // namespace hf::tool::bench
