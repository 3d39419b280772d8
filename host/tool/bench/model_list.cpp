#include "host/tool/bench/model_list.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "host/tool/render_options_cli.hpp"

namespace hf::tool::bench {

namespace {

/// The paper's test models, in models/.
constexpr const char* k_default_models[] = {"sphere.hf", "chair.hf", "ant.hf", "tiger.hf"};

/// The .hf files of `folder`, sorted; none when it is missing.
std::vector<std::string> folder_models(const std::filesystem::path& folder) {
    std::vector<std::string> models;
    std::error_code error;
    for (auto it = std::filesystem::directory_iterator(folder, error);
         !error && it != std::filesystem::directory_iterator(); it.increment(error)) {
        if (it->path().extension() == ".hf") {
            models.push_back(it->path().string());
        }
    }
    std::sort(models.begin(), models.end());
    return models;
}

} // namespace

std::vector<std::string> model_list(const BenchArguments& arguments) {
    if (!arguments.models.empty()) {
        return arguments.models;
    }
    if (arguments.corpus) {
        const std::filesystem::path root = arguments.models_dir;
        std::vector<std::string> models;
        for (const std::filesystem::path& folder : {root, root / "others", root / "corpus"}) {
            const std::vector<std::string> found = folder_models(folder);
            models.insert(models.end(), found.begin(), found.end());
        }
        if (models.empty()) {
            throw UsageError{"--corpus: no .hf files in " + root.string() +
                             ", its others/ or corpus/ folders"};
        }
        return models;
    }
    std::vector<std::string> models;
    for (const char* name : k_default_models) {
        models.push_back((std::filesystem::path(arguments.models_dir) / name).string());
    }
    return models;
}

} // namespace hf::tool::bench
