#include "tests/gpu/model_cases.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "tests/data_files.hpp"

namespace hf::test {
namespace {

/// Models whose main object is not the front end's default (see the models' README).
const std::map<std::string, std::string> k_objects = {
    {"paulbourke_HF_prog_CSGobj.hf", "csgobj"},
    {"glsl_reserved_names.hf", "main"},
};

/// The OSMesa subset: CSG operators, while/if, and object calls with array arguments.
const char* const k_osmesa_files[] = {"csg.hf", "paulbourke_HF_sample.hf",
                                      "paulbourke_HF_prog_CSGobj.hf"};

ModelCase make_case(const std::string& tag, const std::filesystem::path& path) {
    std::string name = tag + "_" + path.stem().string();
    std::replace_if(
        name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) == 0; }, '_');
    const auto object = k_objects.find(path.filename().string());
    return {name, path, object == k_objects.end() ? "" : object->second};
}

std::vector<ModelCase> folder_cases(const std::string& tag, const std::filesystem::path& folder) {
    std::vector<ModelCase> cases;
    for (const std::filesystem::path& file : data_files(folder, ".hf")) {
        cases.push_back(make_case(tag, file));
    }
    std::sort(cases.begin(), cases.end(),
              [](const ModelCase& a, const ModelCase& b) { return a.name < b.name; });
    return cases;
}

} // namespace

CompiledCase compile_case(const ModelCase& model, bool with_glsl) {
    CompiledCase result;
    result.source = read_source_file(model.path.string(), result.error);
    if (!result.source) {
        return result;
    }
    CompileOptions options;
    options.object = model.object;
    options.emit_glsl = with_glsl;
    result.compiled = compile(*result.source, options);
    if (!result.compiled.ok) {
        result.error = format_diagnostics(*result.source, result.compiled.diagnostics);
        return result;
    }
    result.params.assign(static_cast<std::size_t>(result.compiled.info.param_count), 0.0f);
    if (result.compiled.info.params) {
        const std::vector<double>& given = *result.compiled.info.params;
        for (std::size_t i = 0; i < result.params.size() && i < given.size(); ++i) {
            result.params[i] = static_cast<float>(given[i]);
        }
    }
    return result;
}

std::vector<ModelCase> render_model_cases() {
    std::vector<ModelCase> cases = folder_cases("models", HFSKETCH_MODELS_DIR);
    for (ModelCase& other : folder_cases("others", HFSKETCH_OTHERS_MODELS_DIR)) {
        cases.push_back(std::move(other));
    }
    return cases;
}

std::vector<ModelCase> all_model_cases() {
    std::vector<ModelCase> cases = render_model_cases();
    // The spec programs that must work: GLSL-colliding names, evaluation order, loops.
    for (ModelCase& spec : folder_cases("spec", HFSKETCH_SPEC_VALID_DIR)) {
        cases.push_back(std::move(spec));
    }
    return cases;
}

std::vector<ModelCase> osmesa_model_cases() {
    std::vector<ModelCase> cases;
    for (const char* file : k_osmesa_files) {
        cases.push_back(
            make_case("others", std::filesystem::path(HFSKETCH_OTHERS_MODELS_DIR) / file));
    }
    return cases;
}

void expect_model_folders() {
    expect_data_folder(HFSKETCH_MODELS_DIR, ".hf", "the project's models");
    expect_data_folder(HFSKETCH_OTHERS_MODELS_DIR, ".hf", "the models written by others");
    expect_data_folder(HFSKETCH_SPEC_VALID_DIR, ".hf", "the spec programs that must work");
}

} // namespace hf::test
